// What each side of the hybrid's grid is, as the coupling's neighbourhoods see it: a periodic
// axis continues on the far side, a reflecting side is a mirror, any other side (outflow) is
// the end of what is known.
#pragma once

namespace blast::hybrid {

struct GridSides {
  bool periodic_x = false, periodic_y = false;
  bool reflect_x_low = false, reflect_x_high = false, reflect_y_low = false, reflect_y_high = false;
};

}  // namespace blast::hybrid
