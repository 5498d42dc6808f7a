// See region_area.hpp.
#include "fvm/region_area.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace blast {
namespace {

/// Integral of sqrt(r^2 - t^2) from 0 to t (0 <= t <= r).
double chord_integral(double t, double radius) {
  const double s = std::sqrt(std::max(radius * radius - t * t, 0.0));
  return 0.5 * (t * s + radius * radius * std::asin(std::min(t / radius, 1.0)));
}

/// Area of the disk (centre at the origin) within [0, x] x [0, y], x, y >= 0:
/// the integral over t in [0, min(x, r)] of min(y, sqrt(r^2 - t^2)).
double corner_area(double x, double y, double radius) {
  if (x * x + y * y <= radius * radius) return x * y;  // the whole rectangle is inside
  const double x_end = std::min(x, radius);
  if (y >= radius) return chord_integral(x_end, radius);
  // Up to t = a the height is y; beyond, the circle's.
  const double a = std::sqrt(radius * radius - y * y);
  if (x_end <= a) return y * x_end;
  return y * a + chord_integral(x_end, radius) - chord_integral(a, radius);
}

/// Area of the disk within [a0, a1] x [b0, b1] in the first quadrant (0 <= a0 <= a1,
/// 0 <= b0 <= b1). The arguments are put in one order first so that the transposed rectangle
/// gives the same floating-point operations.
double quadrant_area(double a0, double a1, double b0, double b1, double radius) {
  if (a1 <= a0 || b1 <= b0) return 0.0;
  if (std::pair{b0, b1} < std::pair{a0, a1}) {
    std::swap(a0, b0);
    std::swap(a1, b1);
  }
  return corner_area(a1, b1, radius) - corner_area(a0, b1, radius) - corner_area(a1, b0, radius) +
         corner_area(a0, b0, radius);
}

}  // namespace

double circle_rectangle_area(double cx, double cy, double radius, double x0, double x1,
                             double y0, double y1) {
  // Relative to the centre, split into the parts in each quadrant, each mirrored into the first.
  const double u0 = x0 - cx, u1 = x1 - cx, v0 = y0 - cy, v1 = y1 - cy;
  const double right0 = std::max(u0, 0.0), right1 = std::max(u1, 0.0);
  const double left0 = std::max(-u1, 0.0), left1 = std::max(-u0, 0.0);
  const double up0 = std::max(v0, 0.0), up1 = std::max(v1, 0.0);
  const double down0 = std::max(-v1, 0.0), down1 = std::max(-v0, 0.0);
  std::array<double, 4> parts{quadrant_area(right0, right1, up0, up1, radius),
                              quadrant_area(left0, left1, up0, up1, radius),
                              quadrant_area(right0, right1, down0, down1, radius),
                              quadrant_area(left0, left1, down0, down1, radius)};
  // Summed in sorted order: a mirrored rectangle permutes the parts, not the sum.
  std::sort(parts.begin(), parts.end());
  return ((parts[0] + parts[1]) + parts[2]) + parts[3];
}

}  // namespace blast
