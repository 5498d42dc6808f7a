// Exact area of a circle inside an axis-aligned rectangle, for the area-weighted cells a charge's
// edge cuts (issue 2: "circle 'charge' with area-weighted partial cells").
//
// Why not only sub-sampling: the paper's 1 kt charge (r = 0.288 m) sits inside one 80 cm hybrid
// cell, where 8 x 8 samples see 24 of them inside, 0.24 m^2 for pi r^2 = 0.2606 m^2 — the blast
// lost 8 % of its energy before the first step. The exact area makes the charge's energy
// p / (gamma - 1) * pi r^2 on every grid, the energy the Sedov-Taylor reference is given.
#pragma once

namespace blast {

/// Area of {(x - cx)^2 + (y - cy)^2 < radius^2} within [x0, x1] x [y0, y1] (x0 <= x1, y0 <= y1).
/// Mirror images and transposes of a rectangle about the centre give bit-identical areas, so a
/// symmetric charge gives symmetric cells to the last bit.
[[nodiscard]] double circle_rectangle_area(double cx, double cy, double radius, double x0,
                                           double x1, double y0, double y1);

}  // namespace blast
