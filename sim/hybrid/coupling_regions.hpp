// Step 3 of the hybrid coupling (Myers et al. 2024, sec. 4 and Fig. 3C): the flagged cells grown
// by `active_width` cells are SPH-active; the next `boundary_width` cells around them are SPH
// boundary (frozen particles that take FVM values); every other cell is FVM only.
//
// "Grown by w cells" is the square (Chebyshev) dilation: a cell is within w of a flagged cell if
// both |di| <= w and |dj| <= w. It is computed as two separable running-window passes on
// integer counts, so a flag is never lost whatever the width (the paper's code can drop an
// isolated flag for large widths).
#pragma once

#include <cstdint>
#include <vector>

#include "hybrid/grid_sides.hpp"

namespace blast::hybrid {

/// 1 where a flagged cell lies within `width` cells (square neighbourhood), row-major [ny][nx].
[[nodiscard]] std::vector<std::uint8_t> dilate(const std::vector<std::uint8_t>& flags, int nx,
                                               int ny, int width, GridSides sides = {});

/// The cells of `set` whose whole (2 width + 1)^2 square lies in `set`. Across a periodic side
/// the square continues on the far side; across a reflecting side it sees the mirror image of
/// the set; beyond an outflow side it sees cells outside the set (nothing is known there, and a
/// closing must not fill towards it). With every side taken as outside (as this once was), a
/// shock tube a few cells high had every cell near a side and no gap along it was ever closed,
/// and the blast centre of a quadrant run, a hole the two mirror walls bound, was never filled.
/// coupling_regions() adds the closing to the active set, so a region touching the domain edge
/// is not eaten from that side.
[[nodiscard]] std::vector<std::uint8_t> erode(const std::vector<std::uint8_t>& set, int nx, int ny,
                                              int width, GridSides sides = {});

/// CellRegion per cell (0 FVM only, 1 SPH boundary, 2 SPH active), row-major [ny][nx]: active
/// within active_width of a flag, gaps of up to 2 gap_fill cells between active cells closed,
/// then boundary_width cells of boundary around the active set.
[[nodiscard]] std::vector<std::int8_t> coupling_regions(const std::vector<std::uint8_t>& flags,
                                                        int nx, int ny, int active_width,
                                                        int boundary_width, int gap_fill = 0,
                                                        GridSides sides = {});

}  // namespace blast::hybrid
