// See coupling_regions.hpp.
#include "hybrid/coupling_regions.hpp"

#include <algorithm>

#include "run/simulation.hpp"

namespace blast::hybrid {
namespace {

/// Running-window maximum along one axis: out[k] = 1 if any of the 2 width + 1 entries centred
/// on k (clipped at the ends) is set. `count` entries, `step` apart, starting at `first`.
void window_pass(const std::vector<std::uint8_t>& in, std::vector<std::uint8_t>& out,
                 std::size_t first, std::size_t step, int count, int width) {
  int inside = 0;  // set entries in the window [k - width, k + width]
  for (int k = 0; k < std::min(width, count); ++k) inside += in[first + k * step];
  for (int k = 0; k < count; ++k) {
    if (k + width < count) inside += in[first + static_cast<std::size_t>(k + width) * step];
    if (k - width - 1 >= 0) inside -= in[first + static_cast<std::size_t>(k - width - 1) * step];
    out[first + static_cast<std::size_t>(k) * step] = inside > 0 ? 1 : 0;
  }
}

}  // namespace

std::vector<std::uint8_t> dilate(const std::vector<std::uint8_t>& flags, int nx, int ny,
                                 int width) {
  if (width <= 0) return flags;
  std::vector<std::uint8_t> rows(flags.size(), 0), both(flags.size(), 0);
  for (int j = 0; j < ny; ++j) {
    window_pass(flags, rows, static_cast<std::size_t>(j) * nx, 1, nx, width);
  }
  for (int i = 0; i < nx; ++i) {
    window_pass(rows, both, static_cast<std::size_t>(i), static_cast<std::size_t>(nx), ny, width);
  }
  return both;
}

std::vector<std::uint8_t> erode(const std::vector<std::uint8_t>& set, int nx, int ny, int width) {
  if (width <= 0) return set;
  std::vector<std::uint8_t> complement(set.size());
  for (std::size_t k = 0; k < set.size(); ++k) complement[k] = set[k] ? 0 : 1;
  std::vector<std::uint8_t> grown = dilate(complement, nx, ny, width);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * nx + i;
      const bool near_edge = i < width || j < width || i >= nx - width || j >= ny - width;
      grown[k] = grown[k] || near_edge ? 0 : 1;
    }
  }
  return grown;
}

std::vector<std::int8_t> coupling_regions(const std::vector<std::uint8_t>& flags, int nx, int ny,
                                          int active_width, int boundary_width, int gap_fill) {
  // Closing (dilation then erosion by gap_fill) fills the gaps of up to 2 gap_fill cells
  // between active patches, so that no ring of frozen particles appears inside the SPH region.
  std::vector<std::uint8_t> active = dilate(flags, nx, ny, active_width);
  const std::vector<std::uint8_t> closed =
      erode(dilate(active, nx, ny, gap_fill), nx, ny, gap_fill);
  for (std::size_t k = 0; k < active.size(); ++k) active[k] = active[k] || closed[k] ? 1 : 0;
  const std::vector<std::uint8_t> sph = dilate(active, nx, ny, boundary_width);
  std::vector<std::int8_t> region(flags.size());
  for (std::size_t k = 0; k < flags.size(); ++k) {
    region[k] = static_cast<std::int8_t>(active[k] ? CellRegion::sph_active
                                         : sph[k]  ? CellRegion::sph_boundary
                                                   : CellRegion::fvm_only);
  }
  return region;
}

}  // namespace blast::hybrid
