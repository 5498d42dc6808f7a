// See view_window.hpp.
#include "render/view_window.hpp"

namespace blast::render {

ViewWindow frame_view(const RenderControls& controls, const GridGeometry& grid) {
  if (controls.view) {
    const auto& v = *controls.view;
    return {v[0], v[1], v[2], v[3]};
  }
  return {grid.x_min, grid.x_min + grid.nx * grid.dx, grid.y_min, grid.y_min + grid.ny * grid.dy};
}

}  // namespace blast::render
