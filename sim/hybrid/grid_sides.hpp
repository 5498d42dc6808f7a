// What each side of the hybrid's grid is, as the coupling's neighbourhoods see it: a periodic
// axis continues on the far side, a reflecting side is a mirror, any other side (outflow) is
// the end of what is known.
#pragma once

#include <array>

#include "scene/scene.hpp"

namespace blast::hybrid {

struct GridSides {
  bool periodic_x = false, periodic_y = false;
  bool reflect_x_low = false, reflect_x_high = false, reflect_y_low = false, reflect_y_high = false;

  /// An outflow side: neither periodic nor reflecting. Sides in Domain::boundary's order
  /// (0 x low, 1 x high, 2 y low, 3 y high).
  [[nodiscard]] bool open(int side) const {
    const bool periodic = side < 2 ? periodic_x : periodic_y;
    const bool reflect = side == 0   ? reflect_x_low
                         : side == 1 ? reflect_x_high
                         : side == 2 ? reflect_y_low
                                     : reflect_y_high;
    return !periodic && !reflect;
  }
};

/// The sides of a simulated domain's boundary (simulated_domain(): a quadrant's inner sides
/// are mirrors).
[[nodiscard]] inline GridSides grid_sides(const std::array<BoundaryKind, 4>& boundary) {
  return {boundary[0] == BoundaryKind::periodic, boundary[2] == BoundaryKind::periodic,
          boundary[0] == BoundaryKind::reflect,  boundary[1] == BoundaryKind::reflect,
          boundary[2] == BoundaryKind::reflect,  boundary[3] == BoundaryKind::reflect};
}

}  // namespace blast::hybrid
