// See neighbour_list.hpp. The relation r_ij < support max(h_i, h_j) is the union of two gather
// relations, "j within i's support" and "i within j's support". Each point gathers within its
// own support (a query whose radius is its own, so dense regions of small h scan few cells);
// the pairs that only the other side's support covers are then added to the owner's list in
// reverse. Counting first and filling second lands the lists in one array without locks.
#include "sph/neighbour_list.hpp"

#include <omp.h>

#include <algorithm>

#include "sph/particles.hpp"

namespace blast::sph {
namespace {

/// Appends to `out` the points (their indices, not their cell-order positions) within
/// support * hi of (xi, yi), except `self`. Branch-free: every candidate of a range is written
/// and the count advances only for those inside (a quarter of the candidates are not, at random,
/// and the branch of an `if (inside) push_back` mispredicted that often).
void gather(const CellList& cells, double xi, double yi, double hi, double support,
            std::uint32_t self, std::vector<std::uint32_t>& out) {
  const double reach = support * hi, reach2 = reach * reach;
  const double* sx = cells.sorted_x().data();
  const double* sy = cells.sorted_y().data();
  const std::uint32_t* order = cells.order().data();
  cells.for_each_range_in_disc(xi, yi, reach, [&](std::uint32_t begin, std::uint32_t end) {
    std::size_t size = out.size();
    out.resize(size + (end - begin));
    std::uint32_t* write = out.data();
    for (std::uint32_t k = begin; k < end; ++k) {
      const double dx = sx[k] - xi, dy = sy[k] - yi;
      const std::uint32_t point = order[k];
      write[size] = point;
      size += static_cast<std::size_t>((dx * dx + dy * dy < reach2) & (point != self));
    }
    out.resize(size);
  });
}

}  // namespace

void build_neighbour_list(const CellList& cells, const double* x, const double* y, const double* h,
                          std::size_t owners, double support, NeighbourList& list,
                          NeighbourScratch& scratch) {
  const long points = static_cast<long>(cells.size());
  const long count = static_cast<long>(owners);

  // 1. Every point's gather list (ghosts too: a ghost of large h can reach a real particle), in
  //    one search: each thread gathers a contiguous range of points into its own buffer and
  //    counts; the buffers are then copied into place (a range's lists are contiguous).
  NeighbourList& own = scratch.own;
  own.offset.assign(static_cast<std::size_t>(points) + 1, 0);
  auto& gathered = scratch.gathered;
#pragma omp parallel if (points >= kParallelPairLoops)
  {
#pragma omp single
    gathered.resize(static_cast<std::size_t>(omp_get_num_threads()));
    std::vector<std::uint32_t>& mine = gathered[static_cast<std::size_t>(omp_get_thread_num())];
    mine.clear();
    long first = points, last = 0;
#pragma omp for schedule(static) nowait
    for (long a = 0; a < points; ++a) {
      first = std::min(first, a), last = a + 1;
      const std::size_t before = mine.size();
      gather(cells, x[a], y[a], h[a], support, static_cast<std::uint32_t>(a), mine);
      own.offset[static_cast<std::size_t>(a) + 1] =
          static_cast<std::uint32_t>(mine.size() - before);
    }
#pragma omp barrier
#pragma omp single
    {
      for (long a = 0; a < points; ++a) own.offset[a + 1] += own.offset[a];
      own.index.resize(own.offset.back());
    }
    if (first < last) std::copy(mine.begin(), mine.end(), own.index.begin() + own.offset[first]);
  }

  // 2. Pairs (b, a) where a gathered owner b but b's own support does not reach a.
  auto& reverse = scratch.reverse;
#pragma omp parallel if (points >= kParallelPairLoops)
  {
#pragma omp single
    reverse.resize(static_cast<std::size_t>(omp_get_num_threads()));
    auto& mine = reverse[static_cast<std::size_t>(omp_get_thread_num())];
    mine.clear();
#pragma omp for schedule(static, 512)
    for (long a = 0; a < points; ++a) {
      for (std::uint32_t n = own.offset[a]; n < own.offset[a + 1]; ++n) {
        const std::uint32_t b = own.index[n];
        if (b >= owners) continue;
        const double dx = x[a] - x[b], dy = y[a] - y[b];
        const double reach = support * h[b];
        if (!(dx * dx + dy * dy < reach * reach))
          mine.emplace_back(b, static_cast<std::uint32_t>(a));
      }
    }
  }

  // 3. Each owner's list: its gather list, then its reverse pairs.
  std::vector<std::uint32_t>& extra = scratch.extra;
  extra.assign(owners + 1, 0);
  for (const auto& part : reverse) {
    for (const auto& [b, a] : part) ++extra[b + 1];
  }
  list.offset.assign(owners + 1, 0);
  for (std::size_t i = 0; i < owners; ++i) {
    list.offset[i + 1] = list.offset[i] + (own.offset[i + 1] - own.offset[i]) + extra[i + 1];
  }
  list.index.resize(list.offset[owners]);
#pragma omp parallel for schedule(static, 512) if (count >= kParallelSimpleLoops)
  for (long i = 0; i < count; ++i) {
    std::copy(own.index.begin() + own.offset[i], own.index.begin() + own.offset[i + 1],
              list.index.begin() + list.offset[i]);
  }
  std::vector<std::uint32_t>& next = scratch.next;
  next.resize(owners);
  for (std::size_t i = 0; i < owners; ++i) {
    next[i] = list.offset[i] + (own.offset[i + 1] - own.offset[i]);
  }
  for (const auto& part : reverse) {
    for (const auto& [b, a] : part) list.index[next[b]++] = a;
  }
}

}  // namespace blast::sph
