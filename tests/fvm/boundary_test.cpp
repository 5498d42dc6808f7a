// Ghost-cell filling: every boundary kind on every side, corners included.
#include <catch2/catch.hpp>

#include "fvm/boundary.hpp"

using namespace blast;

namespace {

GridGeometry small_grid() {
  GridGeometry g;
  g.nx = 5;
  g.ny = 4;
  g.ghost_cells = 4;
  return g;
}

/// Interior cell (i, j) gets density 1 + i + 10 j, momentum (i + 1, j + 1), energy 100 + i.
ConservedFields labelled(const GridGeometry& g) {
  ConservedFields f;
  f.resize(g.size());
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const auto k = g.index(i, j);
      f.density[k] = 1 + i + 10 * j;
      f.momentum_x[k] = i + 1;
      f.momentum_y[k] = j + 1;
      f.energy[k] = 100 + i;
    }
  }
  return f;
}

}  // namespace

TEST_CASE("outflow ghosts copy the nearest interior cell", "[boundary]") {
  const GridGeometry g = small_grid();
  ConservedFields f = labelled(g);
  fill_ghost_cells(g, {BoundaryKind::outflow, BoundaryKind::outflow, BoundaryKind::outflow,
                       BoundaryKind::outflow},
                   f);
  for (int gh = 1; gh <= 4; ++gh) {
    CHECK(f.density[g.index(-gh, 1)] == f.density[g.index(0, 1)]);
    CHECK(f.density[g.index(g.nx - 1 + gh, 1)] == f.density[g.index(g.nx - 1, 1)]);
    CHECK(f.density[g.index(2, -gh)] == f.density[g.index(2, 0)]);
    CHECK(f.density[g.index(2, g.ny - 1 + gh)] == f.density[g.index(2, g.ny - 1)]);
    // corners
    CHECK(f.density[g.index(-gh, -gh)] == f.density[g.index(0, 0)]);
    CHECK(f.density[g.index(g.nx - 1 + gh, g.ny - 1 + gh)] ==
          f.density[g.index(g.nx - 1, g.ny - 1)]);
  }
}

TEST_CASE("reflecting ghosts mirror the interior and flip only the normal momentum",
          "[boundary]") {
  const GridGeometry g = small_grid();
  ConservedFields f = labelled(g);
  fill_ghost_cells(g, {BoundaryKind::reflect, BoundaryKind::reflect, BoundaryKind::reflect,
                       BoundaryKind::reflect},
                   f);
  for (int k = 0; k < 3; ++k) {
    const auto ghost = g.index(-1 - k, 1), mirror = g.index(k, 1);
    CHECK(f.density[ghost] == f.density[mirror]);
    CHECK(f.momentum_x[ghost] == -f.momentum_x[mirror]);
    CHECK(f.momentum_y[ghost] == f.momentum_y[mirror]);
    CHECK(f.energy[ghost] == f.energy[mirror]);
    const auto ghost_high = g.index(g.nx + k, 1), mirror_high = g.index(g.nx - 1 - k, 1);
    CHECK(f.momentum_x[ghost_high] == -f.momentum_x[mirror_high]);
    CHECK(f.density[ghost_high] == f.density[mirror_high]);
  }
  for (int k = 0; k < 3; ++k) {
    const auto ghost = g.index(2, -1 - k), mirror = g.index(2, k);
    CHECK(f.momentum_y[ghost] == -f.momentum_y[mirror]);
    CHECK(f.momentum_x[ghost] == f.momentum_x[mirror]);
    const auto ghost_high = g.index(2, g.ny + k), mirror_high = g.index(2, g.ny - 1 - k);
    CHECK(f.momentum_y[ghost_high] == -f.momentum_y[mirror_high]);
  }
  // A corner ghost is the double mirror: both momenta flipped.
  CHECK(f.momentum_x[g.index(-1, -1)] == -f.momentum_x[g.index(0, 0)]);
  CHECK(f.momentum_y[g.index(-1, -1)] == -f.momentum_y[g.index(0, 0)]);
}

TEST_CASE("periodic ghosts wrap around", "[boundary]") {
  const GridGeometry g = small_grid();
  ConservedFields f = labelled(g);
  fill_ghost_cells(g, {BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic,
                       BoundaryKind::periodic},
                   f);
  for (int gh = 1; gh <= 4; ++gh) {
    CHECK(f.density[g.index(-gh, 2)] == f.density[g.index(g.nx - gh, 2)]);
    CHECK(f.density[g.index(g.nx - 1 + gh, 2)] == f.density[g.index(gh - 1, 2)]);
    CHECK(f.density[g.index(1, -gh)] == f.density[g.index(1, g.ny - gh)]);
  }
  CHECK(f.density[g.index(-1, -1)] == f.density[g.index(g.nx - 1, g.ny - 1)]);
}
