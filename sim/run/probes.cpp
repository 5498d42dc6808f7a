// See probes.hpp.
#include "run/probes.hpp"

#include <algorithm>
#include <cmath>

namespace blast {

RadialProfile radial_density_profile(const GridGeometry& g, const ConservedFields& fields,
                                     std::array<double, 2> center, double bin_width) {
  double max_radius = 0.0;
  for (double x : {g.x_min, g.x_min + g.nx * g.dx}) {
    for (double y : {g.y_min, g.y_min + g.ny * g.dy}) {
      max_radius = std::max(max_radius, std::hypot(x - center[0], y - center[1]));
    }
  }
  const std::size_t bins = static_cast<std::size_t>(max_radius / bin_width) + 1;
  std::vector<double> sum(bins, 0.0), count(bins, 0.0);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const double r = std::hypot(g.x_center(i) - center[0], g.y_center(j) - center[1]);
      const std::size_t b = std::min(bins - 1, static_cast<std::size_t>(r / bin_width));
      sum[b] += fields.density[g.index(i, j)];
      count[b] += 1.0;
    }
  }
  RadialProfile profile;
  profile.bin_width = bin_width;
  for (std::size_t b = 0; b < bins; ++b) {
    if (count[b] == 0.0) continue;
    profile.radius.push_back((static_cast<double>(b) + 0.5) * bin_width);
    profile.density.push_back(sum[b] / count[b]);
  }
  return profile;
}

PeakDensity peak_density(const GridGeometry& g, const ConservedFields& fields,
                         std::array<double, 2> center) {
  PeakDensity peak{-1.0, 0.0};
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const double rho = fields.density[g.index(i, j)];
      if (rho > peak.density) {
        peak = {rho, std::hypot(g.x_center(i) - center[0], g.y_center(j) - center[1])};
      }
    }
  }
  return peak;
}

PeakDensity profile_peak(const RadialProfile& profile) {
  PeakDensity peak;
  for (std::size_t b = 0; b < profile.density.size(); ++b) {
    if (profile.density[b] > peak.density) peak = {profile.density[b], profile.radius[b]};
  }
  return peak;
}

double shock_radius(const RadialProfile& profile, double ambient_density) {
  const auto& rho = profile.density;
  if (rho.empty()) return 0.0;
  const std::size_t peak =
      static_cast<std::size_t>(std::max_element(rho.begin(), rho.end()) - rho.begin());
  if (rho[peak] < 1.01 * ambient_density) return 0.0;
  if (peak == 0 || peak + 1 >= rho.size()) return profile.radius[peak];
  // Vertex of the parabola through (peak - 1, peak, peak + 1), equally spaced bins.
  const double below = rho[peak - 1], at = rho[peak], above = rho[peak + 1];
  const double curvature = below - 2.0 * at + above;
  const double offset = curvature < 0.0 ? 0.5 * (below - above) / curvature : 0.0;
  return profile.radius[peak] + offset * (profile.radius[peak + 1] - profile.radius[peak]);
}

}  // namespace blast
