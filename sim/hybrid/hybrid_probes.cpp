// See hybrid_probes.hpp.
#include "hybrid/hybrid_probes.hpp"

#include <cmath>
#include <stdexcept>

#include "hybrid/injection_map.hpp"

namespace blast::hybrid {
namespace {

constexpr auto kCellActive = static_cast<std::int8_t>(CellRegion::sph_active);
constexpr auto kBoundaryParticle = static_cast<std::int8_t>(ParticleRegion::boundary);

}  // namespace

double density_l1_error(const GridView& grid, const ParticleView& particles, int beta,
                        const std::function<double(double, double)>& exact_density,
                        double x_low, double x_high) {
  if (grid.geometry == nullptr || grid.region == nullptr) {
    throw std::invalid_argument("hybrid density_l1_error needs a grid with SPH regions");
  }
  const GridGeometry& g = *grid.geometry;
  const std::vector<std::int8_t>& region = *grid.region;
  double error = 0.0, volume = 0.0;
  for (std::size_t n = 0; n < particles.count; ++n) {
    if (particles.region[n] == kBoundaryParticle) continue;
    const double x = particles.position_x[n], y = particles.position_y[n];
    if (x < x_low || x > x_high) continue;
    const long cell = containing_cell(g, x, y);
    if (cell < 0 || region[static_cast<std::size_t>(cell)] != kCellActive) continue;
    const double v = particles.mass[n] / particles.density[n];
    error += v * std::abs(particles.density[n] - exact_density(x, y));
    volume += v;
  }
  const double site_volume = g.dx * g.dy / (static_cast<double>(beta) * beta);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      if (region[static_cast<std::size_t>(j) * g.nx + i] == kCellActive) continue;
      const double density = grid.conserved->density[g.index(i, j)];
      for (const auto& site : cell_sites(g, i, j, beta)) {
        if (site[0] < x_low || site[0] > x_high) continue;
        error += site_volume * std::abs(density - exact_density(site[0], site[1]));
        volume += site_volume;
      }
    }
  }
  return volume > 0.0 ? error / volume : 0.0;
}

namespace {

/// Calls visit(x, y, density) for the samples of the hybrid's gas: active particles in active
/// cells, the lattice sites of the other cells with the cell's density.
template <class Visit>
void for_each_sample(const GridView& grid, const ParticleView& particles, int beta,
                     Visit&& visit) {
  const GridGeometry& g = *grid.geometry;
  const std::vector<std::int8_t>& region = *grid.region;
  for (std::size_t n = 0; n < particles.count; ++n) {
    if (particles.region[n] == kBoundaryParticle) continue;
    const double x = particles.position_x[n], y = particles.position_y[n];
    const long cell = containing_cell(g, x, y);
    if (cell < 0 || region[static_cast<std::size_t>(cell)] != kCellActive) continue;
    visit(x, y, particles.density[n]);
  }
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      if (region[static_cast<std::size_t>(j) * g.nx + i] == kCellActive) continue;
      const double density = grid.conserved->density[g.index(i, j)];
      for (const auto& site : cell_sites(g, i, j, beta)) visit(site[0], site[1], density);
    }
  }
}

}  // namespace

RadialProfile radial_density_profile(const GridView& grid, const ParticleView& particles,
                                     int beta, std::array<double, 2> center, double bin_width) {
  if (grid.geometry == nullptr || grid.region == nullptr) {
    throw std::invalid_argument("hybrid radial_density_profile needs a grid with SPH regions");
  }
  std::vector<double> sum, count;
  for_each_sample(grid, particles, beta, [&](double x, double y, double density) {
    const auto bin =
        static_cast<std::size_t>(std::hypot(x - center[0], y - center[1]) / bin_width);
    if (bin >= sum.size()) sum.resize(bin + 1, 0.0), count.resize(bin + 1, 0.0);
    sum[bin] += density;
    count[bin] += 1.0;
  });
  RadialProfile profile;
  profile.bin_width = bin_width;
  // Every bin, equally spaced (shock_radius fits a parabola to three neighbours); a ring
  // without samples (only possible at the centre of an emptied blast) reads 0.
  for (std::size_t b = 0; b < sum.size(); ++b) {
    profile.radius.push_back((static_cast<double>(b) + 0.5) * bin_width);
    profile.density.push_back(count[b] > 0.0 ? sum[b] / count[b] : 0.0);
  }
  return profile;
}

RegionCounts count_regions(const GridView& grid) {
  RegionCounts counts;
  for (std::int8_t r : *grid.region) {
    if (r == kCellActive) {
      ++counts.sph_active;
    } else if (r == static_cast<std::int8_t>(CellRegion::sph_boundary)) {
      ++counts.sph_boundary;
    } else {
      ++counts.fvm_only;
    }
  }
  return counts;
}

}  // namespace blast::hybrid
