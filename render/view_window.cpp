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

GridGeometry domain_geometry(const Domain& domain) {
  GridGeometry g;
  g.nx = g.ny = 1;
  g.ghost_cells = 0;
  g.x_min = domain.x_min;
  g.y_min = domain.y_min;
  g.dx = domain.x_max - domain.x_min;
  g.dy = domain.y_max - domain.y_min;
  return g;
}

}  // namespace blast::render
