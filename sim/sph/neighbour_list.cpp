// See neighbour_list.hpp. Two passes over the candidates (count, then fill) so that the lists
// land in one array without locks; the candidate scans are contiguous and cheap next to the pair
// work that follows.
#include "sph/neighbour_list.hpp"

#include <algorithm>

#include "sph/particles.hpp"

namespace blast::sph {
namespace {

/// Calls found(j) for each neighbour j of owner i, in cell order.
template <class Found>
void scan_neighbours(const CellList& cells, const double* h_sorted, double xi, double yi, double hi,
                     double support, Found&& found) {
  const std::vector<double>& sx = cells.sorted_x();
  const std::vector<double>& sy = cells.sorted_y();
  cells.for_each_range(xi, yi, [&](std::uint32_t begin, std::uint32_t end) {
    for (std::uint32_t k = begin; k < end; ++k) {
      const double dx = sx[k] - xi, dy = sy[k] - yi;
      const double reach = support * std::max(hi, h_sorted[k]);
      if (dx * dx + dy * dy < reach * reach) found(k);
    }
  });
}

}  // namespace

void build_neighbour_list(const CellList& cells, const double* x, const double* y, const double* h,
                          std::size_t owners, double support, NeighbourList& list) {
  const std::vector<std::uint32_t>& order = cells.order();
  const std::size_t n = cells.size();
  std::vector<double> h_sorted(n);
  for (std::size_t k = 0; k < n; ++k) h_sorted[k] = h[order[k]];

  list.offset.assign(owners + 1, 0);
  const long count = static_cast<long>(owners);
#pragma omp parallel for schedule(static, 512) if (count >= kParallelPairLoops)
  for (long i = 0; i < count; ++i) {
    std::uint32_t found = 0;
    scan_neighbours(cells, h_sorted.data(), x[i], y[i], h[i], support,
                    [&](std::uint32_t k) { found += order[k] != static_cast<std::uint32_t>(i); });
    list.offset[static_cast<std::size_t>(i) + 1] = found;
  }
  for (std::size_t i = 0; i < owners; ++i) list.offset[i + 1] += list.offset[i];
  list.index.resize(list.offset[owners]);
#pragma omp parallel for schedule(static, 512) if (count >= kParallelPairLoops)
  for (long i = 0; i < count; ++i) {
    std::uint32_t* out = list.index.data() + list.offset[static_cast<std::size_t>(i)];
    scan_neighbours(cells, h_sorted.data(), x[i], y[i], h[i], support, [&](std::uint32_t k) {
      if (order[k] != static_cast<std::uint32_t>(i)) *out++ = order[k];
    });
  }
}

}  // namespace blast::sph
