// The injection map (Myers et al. 2024, sec. 4 and Fig. 3D): beta x beta particle sites per FVM
// cell, on the same lattice as the initial particles (spacing dx / beta, sites at the centres
// of the sub-cells), so that injected particles continue the regular lattice and do not seed
// oscillations.
#pragma once

#include <array>
#include <vector>

#include "fvm/grid.hpp"

namespace blast::hybrid {

/// The beta^2 lattice sites of interior cell (i, j), row by row.
[[nodiscard]] std::vector<std::array<double, 2>> cell_sites(const GridGeometry& geometry, int i,
                                                            int j, int beta);

/// The interior cell that contains a point, as a row-major index j * nx + i; -1 outside.
[[nodiscard]] long containing_cell(const GridGeometry& geometry, double x, double y);

}  // namespace blast::hybrid
