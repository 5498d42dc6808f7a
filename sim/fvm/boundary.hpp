// Ghost-cell filling for the four sides of the grid: outflow (zero gradient), reflecting wall,
// periodic. x sides are filled first, then y sides over the full width, so corners are filled.
#pragma once

#include <array>

#include "fvm/grid.hpp"
#include "scene/scene.hpp"

namespace blast {

/// Boundary kinds in the order x_low, x_high, y_low, y_high (see Side).
using BoundarySet = std::array<BoundaryKind, 4>;

/// Fills every ghost cell of `fields` from the interior according to `boundaries`.
/// - outflow: each ghost copies the nearest interior cell;
/// - reflect: ghost k mirrors interior k across the wall; the normal momentum changes sign;
/// - periodic: ghosts wrap around to the opposite side.
void fill_ghost_cells(const GridGeometry& geometry, const BoundarySet& boundaries,
                      ConservedFields& fields);

}  // namespace blast
