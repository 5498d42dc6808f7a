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
  const bool parallel = points >= kParallelPairLoops;

  // 1. Every point's gather list (ghosts too: a ghost of large h can reach a real particle), in
  //    one search: the threads take chunks of points as they come (the cost of a point varies
  //    with its h along the sorted order: with the halves of a static split, the hybrid 1 kt
  //    blast's gathers ran 1.5x faster on two threads than on one) into their own buffers and
  //    count; the chunks are then copied into place, so the lists do not depend on who
  //    gathered what.
  NeighbourList& own = scratch.own;
  own.offset.assign(static_cast<std::size_t>(points) + 1, 0);
  constexpr long kChunk = 256;
  const long chunks = (points + kChunk - 1) / kChunk;
  scratch.chunk_thread.resize(static_cast<std::size_t>(chunks));
  scratch.chunk_start.resize(static_cast<std::size_t>(chunks));
  auto& gathered = scratch.gathered;
#pragma omp parallel if (parallel)
  {
#pragma omp single
    gathered.resize(static_cast<std::size_t>(omp_get_num_threads()));
    const auto thread = static_cast<std::uint32_t>(omp_get_thread_num());
    // The thread's buffer as a local while it grows: the threads' vector headers share a cache
    // line in `gathered`, and every resize writes one (that false sharing made the gathers run
    // slower on two threads than on one).
    std::vector<std::uint32_t> mine = std::move(gathered[thread]);
    mine.clear();
#pragma omp for schedule(dynamic, 1) nowait
    for (long c = 0; c < chunks; ++c) {
      scratch.chunk_thread[static_cast<std::size_t>(c)] = thread;
      scratch.chunk_start[static_cast<std::size_t>(c)] = mine.size();
      for (long a = c * kChunk; a < std::min(points, (c + 1) * kChunk); ++a) {
        const std::size_t before = mine.size();
        gather(cells, x[a], y[a], h[a], support, static_cast<std::uint32_t>(a), mine);
        own.offset[static_cast<std::size_t>(a) + 1] =
            static_cast<std::uint32_t>(mine.size() - before);
      }
    }
    gathered[thread] = std::move(mine);
#pragma omp barrier
#pragma omp single
    {
      for (long a = 0; a < points; ++a) own.offset[a + 1] += own.offset[a];
      own.index.resize(own.offset.back());
    }
#pragma omp for schedule(static)
    for (long c = 0; c < chunks; ++c) {
      const std::vector<std::uint32_t>& from =
          gathered[scratch.chunk_thread[static_cast<std::size_t>(c)]];
      const std::uint32_t first = own.offset[static_cast<std::size_t>(c * kChunk)];
      const std::uint32_t last =
          own.offset[static_cast<std::size_t>(std::min(points, (c + 1) * kChunk))];
      const auto start =
          from.begin() + static_cast<std::ptrdiff_t>(scratch.chunk_start[static_cast<std::size_t>(c)]);
      std::copy(start, start + (last - first), own.index.begin() + first);
    }
  }

  // 2. Pairs (b, a) where a gathered owner b but b's own support does not reach a; each thread
  //    counts its pairs per owner.
  auto& reverse = scratch.reverse;
  auto& extra = scratch.extra;
#pragma omp parallel if (parallel)
  {
#pragma omp single
    {
      reverse.resize(static_cast<std::size_t>(omp_get_num_threads()));
      extra.resize(reverse.size());
    }
    const auto thread = static_cast<std::size_t>(omp_get_thread_num());
    auto mine = std::move(reverse[thread]);  // a local while it grows, as above
    mine.clear();
    std::vector<std::uint32_t>& counts = extra[thread];
    counts.assign(owners, 0);
#pragma omp for schedule(static, 512)
    for (long a = 0; a < points; ++a) {
      for (std::uint32_t n = own.offset[a]; n < own.offset[a + 1]; ++n) {
        const std::uint32_t b = own.index[n];
        if (b >= owners) continue;
        const double dx = x[a] - x[b], dy = y[a] - y[b];
        const double reach = support * h[b];
        if (!(dx * dx + dy * dy < reach * reach)) {
          mine.emplace_back(b, static_cast<std::uint32_t>(a));
          ++counts[b];
        }
      }
    }
    reverse[thread] = std::move(mine);
  }

  // 3. Each owner's list: its gather list, then its reverse pairs, thread by thread (each
  //    thread's in the order it found them, as a serial merge of the threads' lists would).
  const std::size_t threads = reverse.size();
  list.offset.assign(owners + 1, 0);
  for (std::size_t i = 0; i < owners; ++i) {
    std::uint32_t reversed = 0;
    for (std::size_t t = 0; t < threads; ++t) reversed += extra[t][i];
    list.offset[i + 1] = list.offset[i] + (own.offset[i + 1] - own.offset[i]) + reversed;
  }
  list.index.resize(list.offset[owners]);
#pragma omp parallel if (parallel)
  {
    // Where each thread's reverse pairs of owner i start: after i's gather list and the
    // earlier threads' pairs. (extra[t][i] becomes that position.)
#pragma omp for schedule(static, 512)
    for (long ii = 0; ii < count; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      std::copy(own.index.begin() + own.offset[i], own.index.begin() + own.offset[i + 1],
                list.index.begin() + list.offset[i]);
      std::uint32_t next = list.offset[i] + (own.offset[i + 1] - own.offset[i]);
      for (std::size_t t = 0; t < threads; ++t) {
        const std::uint32_t found = extra[t][i];
        extra[t][i] = next;
        next += found;
      }
    }
    // Each part's pairs to their places (the positions of different parts never overlap).
#pragma omp for schedule(static, 1)
    for (long t = 0; t < static_cast<long>(threads); ++t) {
      std::vector<std::uint32_t>& position = extra[static_cast<std::size_t>(t)];
      for (const auto& [b, a] : reverse[static_cast<std::size_t>(t)]) list.index[position[b]++] = a;
    }
  }
}

}  // namespace blast::sph
