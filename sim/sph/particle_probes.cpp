// See particle_probes.hpp.
#include "sph/particle_probes.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace blast::sph {
namespace {

bool active(const ParticleView& p, std::size_t i) {
  return p.region[i] != static_cast<std::int8_t>(ParticleRegion::boundary);
}

}  // namespace

RadialProfile radial_density_profile(const ParticleView& p, std::array<double, 2> center,
                                     double bin_width) {
  double max_radius = 0.0;
  for (std::size_t i = 0; i < p.count; ++i) {
    if (!active(p, i)) continue;
    max_radius =
        std::max(max_radius, std::hypot(p.position_x[i] - center[0], p.position_y[i] - center[1]));
  }
  const std::size_t bins = static_cast<std::size_t>(max_radius / bin_width) + 1;
  std::vector<double> sum(bins, 0.0), count(bins, 0.0);
  for (std::size_t i = 0; i < p.count; ++i) {
    if (!active(p, i)) continue;
    const double r = std::hypot(p.position_x[i] - center[0], p.position_y[i] - center[1]);
    const std::size_t b = std::min(bins - 1, static_cast<std::size_t>(r / bin_width));
    sum[b] += p.density[i];
    count[b] += 1.0;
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

double density_l1_error(const ParticleView& p,
                        const std::function<double(double, double)>& exact_density, double x_low,
                        double x_high) {
  double error = 0.0, volume = 0.0;
  for (std::size_t i = 0; i < p.count; ++i) {
    if (!active(p, i) || p.position_x[i] < x_low || p.position_x[i] > x_high) continue;
    const double v = p.mass[i] / p.density[i];
    error += v * std::abs(p.density[i] - exact_density(p.position_x[i], p.position_y[i]));
    volume += v;
  }
  return volume > 0.0 ? error / volume : 0.0;
}

PeakDensity peak_density(const ParticleView& p, std::array<double, 2> center) {
  PeakDensity peak;
  for (std::size_t i = 0; i < p.count; ++i) {
    if (!active(p, i) || p.density[i] <= peak.density) continue;
    peak.density = p.density[i];
    peak.radius = std::hypot(p.position_x[i] - center[0], p.position_y[i] - center[1]);
  }
  return peak;
}

}  // namespace blast::sph
