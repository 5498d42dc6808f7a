// The colours of SPH regions, shared by the particle layer, the cell overlay and the legend so
// that a region has one colour everywhere. Chosen to stand out on viridis, inferno and magma.
#pragma once

#include "render/image.hpp"

namespace blast::render {

inline constexpr Rgba k_active_colour{250, 250, 250, 255};   // white
inline constexpr Rgba k_boundary_colour{0, 220, 255, 255};   // cyan
inline constexpr Rgba k_injected_colour{255, 60, 220, 255};  // magenta
inline constexpr Rgba k_removed_colour{255, 90, 30, 255};    // orange-red
inline constexpr float k_active_cell_tint = 0.25f;           // cell overlay opacities
inline constexpr float k_boundary_cell_tint = 0.40f;

}  // namespace blast::render
