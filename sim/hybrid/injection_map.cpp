// See injection_map.hpp.
#include "hybrid/injection_map.hpp"

#include <cmath>

namespace blast::hybrid {

std::vector<std::array<double, 2>> cell_sites(const GridGeometry& g, int i, int j, int beta) {
  std::vector<std::array<double, 2>> sites;
  sites.reserve(static_cast<std::size_t>(beta) * beta);
  const double spacing_x = g.dx / beta, spacing_y = g.dy / beta;
  const double x0 = g.x_min + i * g.dx, y0 = g.y_min + j * g.dy;
  for (int b = 0; b < beta; ++b) {
    for (int a = 0; a < beta; ++a) {
      sites.push_back({x0 + (a + 0.5) * spacing_x, y0 + (b + 0.5) * spacing_y});
    }
  }
  return sites;
}

long containing_cell(const GridGeometry& g, double x, double y) {
  const long i = static_cast<long>(std::floor((x - g.x_min) / g.dx));
  const long j = static_cast<long>(std::floor((y - g.y_min) / g.dy));
  if (i < 0 || j < 0 || i >= g.nx || j >= g.ny) return -1;
  return j * g.nx + i;
}

}  // namespace blast::hybrid
