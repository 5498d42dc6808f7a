// See flagging.hpp.
#include "hybrid/flagging.hpp"

#include <algorithm>
#include <cmath>

namespace blast::hybrid {

std::vector<std::uint8_t> flag_cells(const GridGeometry& g, const PrimitiveFields& q,
                                     const FlagCriteria& criteria) {
  std::vector<std::uint8_t> flags(static_cast<std::size_t>(g.nx) * g.ny, 0);
  const CellField* fields[4] = {&q.density, &q.velocity_x, &q.velocity_y, &q.pressure};
  const std::ptrdiff_t sy = g.stride();
  const bool normalised = criteria.mode == ThresholdMode::normalised;
#pragma omp parallel for schedule(static)
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t k = g.index(i, j);
      if (!criteria.flag_expanding) {
        const double divergence = (q.velocity_x[k + 1] - q.velocity_x[k - 1]) / (2.0 * g.dx) +
                                  (q.velocity_y[k + sy] - q.velocity_y[k - sy]) / (2.0 * g.dy);
        if (divergence > 0.0) {
          flags[static_cast<std::size_t>(j) * g.nx + i] = 0;
          continue;
        }
      }
      bool flagged = false;
      for (int v = 0; v < 4 && !flagged; ++v) {
        const double threshold = criteria.threshold[static_cast<std::size_t>(v)];
        if (threshold <= 0.0) continue;
        const CellField& f = *fields[v];
        const double gx = (f[k + 1] - f[k - 1]) / (2.0 * g.dx);
        const double gy = (f[k + sy] - f[k - sy]) / (2.0 * g.dy);
        double magnitude = std::hypot(gx, gy);
        if (normalised) {
          double scale = std::max(std::abs(f[k]), criteria.reference[static_cast<std::size_t>(v)]);
          if (v == 1 || v == 2) {  // velocities: also against the local sound speed
            scale = std::max(scale, std::sqrt(criteria.gamma * q.pressure[k] / q.density[k]));
          }
          magnitude *= std::min(g.dx, g.dy) / scale;
        }
        flagged = magnitude > threshold;
      }
      flags[static_cast<std::size_t>(j) * g.nx + i] = flagged ? 1 : 0;
    }
  }
  return flags;
}

}  // namespace blast::hybrid
