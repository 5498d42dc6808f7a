// Ghost-cell filling; see boundary.hpp.
#include "fvm/boundary.hpp"

namespace blast {
namespace {

/// Where a ghost cell takes its value from along one axis, and whether the normal momentum flips.
struct GhostSource {
  int interior = 0;
  bool mirror = false;
};

/// Ghost `g` (g < 0 on the low side, g >= n on the high side) of an axis with n interior cells.
GhostSource ghost_source(BoundaryKind kind, int g, int n) {
  const bool low = g < 0;
  switch (kind) {
    case BoundaryKind::outflow:
      return {low ? 0 : n - 1, false};
    case BoundaryKind::reflect:
      return {low ? -1 - g : 2 * n - 1 - g, true};  // ghost -1-k <- k, ghost n+k <- n-1-k
    case BoundaryKind::periodic:
      return {low ? g + n : g - n, false};
  }
  return {0, false};
}

}  // namespace

void fill_ghost_cells(const GridGeometry& geometry, const BoundarySet& boundaries,
                      ConservedFields& fields) {
  const int nx = geometry.nx, ny = geometry.ny, ng = geometry.ghost_cells;
  auto copy_cell = [&](std::size_t to, std::size_t from, bool flip_x, bool flip_y) {
    fields.density[to] = fields.density[from];
    fields.momentum_x[to] = flip_x ? -fields.momentum_x[from] : fields.momentum_x[from];
    fields.momentum_y[to] = flip_y ? -fields.momentum_y[from] : fields.momentum_y[from];
    fields.energy[to] = fields.energy[from];
  };

  // x sides, interior rows only.
  for (int j = 0; j < ny; ++j) {
    for (int g = -ng; g < 0; ++g) {
      const GhostSource low = ghost_source(boundaries[static_cast<int>(Side::x_low)], g, nx);
      copy_cell(geometry.index(g, j), geometry.index(low.interior, j), low.mirror, false);
      const int gh = nx + ng + g;  // nx .. nx+ng-1
      const GhostSource high = ghost_source(boundaries[static_cast<int>(Side::x_high)], gh, nx);
      copy_cell(geometry.index(gh, j), geometry.index(high.interior, j), high.mirror, false);
    }
  }
  // y sides, full width including the x ghosts just filled (this fills the corners).
  for (int g = -ng; g < 0; ++g) {
    const GhostSource low = ghost_source(boundaries[static_cast<int>(Side::y_low)], g, ny);
    const int gh = ny + ng + g;
    const GhostSource high = ghost_source(boundaries[static_cast<int>(Side::y_high)], gh, ny);
    for (int i = -ng; i < nx + ng; ++i) {
      copy_cell(geometry.index(i, g), geometry.index(i, low.interior), false, low.mirror);
      copy_cell(geometry.index(i, gh), geometry.index(i, high.interior), false, high.mirror);
    }
  }
}

}  // namespace blast
