// The scalar a frame or a lineout shows, from the three places it can come from: a grid cell
// (conserved variables -> primitive, or |grad rho| by central differences for schlieren), an
// SPH particle, and a primitive state (the analytic reference). One definition per field, so
// grid, particles and reference always mean the same quantity.
#pragma once

#include <string>
#include <vector>

#include "eos/ideal_gas.hpp"
#include "run/simulation.hpp"
#include "scene/render_controls.hpp"

namespace blast::render {

/// The field's value for a primitive state; NaN for schlieren (not a point quantity).
[[nodiscard]] double primitive_value(RenderField field, const Primitive& q, const IdealGas& gas);

/// The field on the interior cells of the grid, row-major with y slowest ([ny][nx]), as float
/// (the texture format). Parallel over rows.
void grid_field_values(const GridView& grid, const IdealGas& gas, RenderField field,
                       std::vector<float>& out);

/// The field at one interior cell (i, j).
[[nodiscard]] double grid_cell_value(const GridView& grid, const IdealGas& gas, RenderField field,
                                     int i, int j);

/// The field of particle k; NaN for schlieren.
[[nodiscard]] double particle_value(RenderField field, const ParticleView& particles,
                                    std::size_t k);

/// A label for titles and axes: "density", "|grad density|", "velocity x", ...
[[nodiscard]] std::string field_label(RenderField field);

}  // namespace blast::render
