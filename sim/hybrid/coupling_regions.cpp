// See coupling_regions.hpp.
#include "hybrid/coupling_regions.hpp"

#include <algorithm>

#include "run/simulation.hpp"

namespace blast::hybrid {
namespace {

/// Running-window maximum along one axis: out[k] = 1 if any of the 2 width + 1 entries centred
/// on k is set. `count` entries, `step` apart, starting at `first`. Not periodic: the window is
/// clipped at the ends (outside counts as unset). Periodic: it wraps around.
void window_pass(const std::vector<std::uint8_t>& in, std::vector<std::uint8_t>& out,
                 std::size_t first, std::size_t step, int count, int width, bool periodic) {
  const auto at = [&](int k) { return in[first + static_cast<std::size_t>(k) * step]; };
  if (periodic && 2 * width + 1 >= count) {  // every window is the whole axis
    int any = 0;
    for (int k = 0; k < count; ++k) any |= at(k);
    for (int k = 0; k < count; ++k) out[first + static_cast<std::size_t>(k) * step] = any ? 1 : 0;
    return;
  }
  const auto wrapped = [&](int k) { return periodic ? (k % count + count) % count : k; };
  const auto inside_axis = [&](int k) { return periodic || (k >= 0 && k < count); };
  int inside = 0;  // set entries in the window [k - width, k + width]
  for (int k = -width; k < width; ++k) {
    if (inside_axis(k)) inside += at(wrapped(k));
  }
  for (int k = 0; k < count; ++k) {
    if (inside_axis(k + width)) inside += at(wrapped(k + width));
    // From k = 1 on, the entry k - width - 1 leaves the window (k = 0's started at -width).
    if (k >= 1 && inside_axis(k - width - 1)) inside -= at(wrapped(k - width - 1));
    out[first + static_cast<std::size_t>(k) * step] = inside > 0 ? 1 : 0;
  }
}

}  // namespace

// A mirror side needs nothing here: the mirror images within `width` of a cell are cells the
// clipped window already holds.
std::vector<std::uint8_t> dilate(const std::vector<std::uint8_t>& flags, int nx, int ny, int width,
                                 GridSides sides) {
  if (width <= 0) return flags;
  std::vector<std::uint8_t> rows(flags.size(), 0), both(flags.size(), 0);
  for (int j = 0; j < ny; ++j) {
    window_pass(flags, rows, static_cast<std::size_t>(j) * nx, 1, nx, width, sides.periodic_x);
  }
  for (int i = 0; i < nx; ++i) {
    window_pass(rows, both, static_cast<std::size_t>(i), static_cast<std::size_t>(nx), ny, width,
                sides.periodic_y);
  }
  return both;
}

std::vector<std::uint8_t> erode(const std::vector<std::uint8_t>& set, int nx, int ny, int width,
                                GridSides sides) {
  if (width <= 0) return set;
  std::vector<std::uint8_t> complement(set.size());
  for (std::size_t k = 0; k < set.size(); ++k) complement[k] = set[k] ? 0 : 1;
  // The complement grown by `width` marks the cells whose square meets a cell outside the set;
  // a mirror side adds nothing the clipped square lacks (see dilate), a periodic one wraps.
  std::vector<std::uint8_t> grown = dilate(complement, nx, ny, width, sides);
  const bool open_x_low = sides.open(0), open_x_high = sides.open(1);
  const bool open_y_low = sides.open(2), open_y_high = sides.open(3);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * nx + i;
      // Beyond an outflow side counts as outside the set.
      const bool near_edge = (open_x_low && i < width) || (open_x_high && i >= nx - width) ||
                             (open_y_low && j < width) || (open_y_high && j >= ny - width);
      grown[k] = grown[k] || near_edge ? 0 : 1;
    }
  }
  return grown;
}

std::vector<std::int8_t> coupling_regions(const std::vector<std::uint8_t>& flags, int nx, int ny,
                                          int active_width, int boundary_width, int gap_fill,
                                          GridSides sides) {
  // Closing (dilation then erosion by gap_fill) fills the gaps of up to 2 gap_fill cells
  // between active patches, so that no ring of frozen particles appears inside the SPH region.
  std::vector<std::uint8_t> active = dilate(flags, nx, ny, active_width, sides);
  const std::vector<std::uint8_t> closed =
      erode(dilate(active, nx, ny, gap_fill, sides), nx, ny, gap_fill, sides);
  for (std::size_t k = 0; k < active.size(); ++k) active[k] = active[k] || closed[k] ? 1 : 0;
  const std::vector<std::uint8_t> sph = dilate(active, nx, ny, boundary_width, sides);
  std::vector<std::int8_t> region(flags.size());
  for (std::size_t k = 0; k < flags.size(); ++k) {
    region[k] = static_cast<std::int8_t>(active[k] ? CellRegion::sph_active
                                         : sph[k]  ? CellRegion::sph_boundary
                                                   : CellRegion::fvm_only);
  }
  return region;
}

}  // namespace blast::hybrid
