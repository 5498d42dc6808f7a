// See accuracy.hpp.
#include "study/accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "hybrid/hybrid_probes.hpp"
#include "reference/radial_solver.hpp"
#include "reference/riemann_reference.hpp"
#include "reference/sedov_taylor.hpp"
#include "run/probes.hpp"
#include "sph/particle_probes.hpp"

namespace blast {
namespace {

const Region& charge_of(const Scene& scene) {
  for (const Region& r : scene.regions) {
    if (r.shape == RegionShape::circle) return r;
  }
  throw std::invalid_argument("scene " + scene.name + " has no circle region (charge)");
}

bool active(const ParticleView& p, std::size_t i) {
  return p.region[i] != static_cast<std::int8_t>(ParticleRegion::boundary);
}

}  // namespace

double farthest_corner(const Scene& scene, std::array<double, 2> c) {
  double far = 0.0;
  for (double x : {scene.domain.x_min, scene.domain.x_max}) {
    for (double y : {scene.domain.y_min, scene.domain.y_max}) {
      far = std::max(far, std::hypot(x - c[0], y - c[1]));
    }
  }
  return far;
}

std::array<double, 2> blast_charge_center(const Scene& scene) {
  return scene.probes.center.value_or(charge_of(scene).center);
}

RadialSolver radial_solver_of(const Scene& scene, int cells, double outer_radius) {
  const Region& charge = charge_of(scene);
  const GasState inside = charge.state, outside = scene.ambient;
  const double radius = charge.radius;
  auto state = [&](double r) {
    const GasState& s = r < radius ? inside : outside;
    return Primitive{s.density, 0.0, 0.0, s.pressure};
  };
  return RadialSolver(scene.gamma, outer_radius, cells, state);
}

RadialAnswer sedov_answer(const Scene& scene, double time) {
  const Region& charge = charge_of(scene);
  const double energy =
      charge.energy ? *charge.energy
                    : charge.state.pressure / (scene.gamma - 1.0) * std::numbers::pi *
                          charge.radius * charge.radius;
  auto sedov = std::make_shared<SedovTaylorSolution>(scene.gamma, energy, scene.ambient.density,
                                                     scene.ambient.pressure);
  RadialAnswer answer;
  answer.density = [sedov, time](double r) { return sedov->at_radius(r, time).density; };
  answer.shock_radius = sedov->shock_radius(time);
  answer.center = scene.probes.center.value_or(charge.center);
  answer.ambient_density = scene.ambient.density;
  answer.name = "Sedov-Taylor";
  return answer;
}

RadialAnswer radial_solver_answer(const Scene& scene, double time, int cells) {
  const std::array<double, 2> center = blast_charge_center(scene);
  RadialSolver solver = radial_solver_of(scene, cells, farthest_corner(scene, center));
  solver.advance_to(time);
  auto profile = std::make_shared<RadialProfile1D>(solver.profile());
  RadialAnswer answer;
  // Linear between the cell centres; the first cell's value inside its centre.
  answer.density = [profile](double r) {
    const auto& x = profile->radius;
    const auto& rho = profile->density;
    if (r <= x.front()) return rho.front();
    if (r >= x.back()) return rho.back();
    const std::size_t k =
        static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), r) - x.begin());
    const double w = (r - x[k - 1]) / (x[k] - x[k - 1]);
    return (1.0 - w) * rho[k - 1] + w * rho[k];
  };
  answer.shock_radius = solver.peak_density_radius();
  answer.center = center;
  answer.ambient_density = scene.ambient.density;
  answer.name = "radial solver, " + std::to_string(cells) + " cells";
  return answer;
}

double tube_density_l1(const Scene& scene, const Simulation& simulation, double time) {
  const RiemannReference exact(scene);
  const auto exact_density = [&](double x, double y) { return exact.at(x, y, time).density; };
  if (auto grid = simulation.grid()) {
    // The hybrid is measured on its own samples, as tests/hybrid/hybrid_sod_test.cpp does: the
    // particles in the SPH-active cells, the coarse cells elsewhere (its coarse cells alone
    // hold the particles' state only averaged over a cell).
    if (scene.method == Method::hybrid && grid->region != nullptr) {
      return hybrid::density_l1_error(*grid, simulation.particles().value_or(ParticleView{}),
                                      scene.hybrid.beta, exact_density, scene.domain.x_min,
                                      scene.domain.x_max);
    }
    return density_l1_error(scene, *grid->geometry, *grid->conserved, time);
  }
  // The domain's x range: the whole tube along x, the whole strip along y.
  return sph::density_l1_error(*simulation.particles(), exact_density, scene.domain.x_min,
                               scene.domain.x_max);
}

PointErrors blast_errors(const Scene& scene, const Simulation& simulation,
                         const RadialAnswer& answer) {
  PointErrors errors;
  const double cutoff = 1.2 * answer.shock_radius;
  const auto c = answer.center;
  double error = 0.0, weight = 0.0;
  RadialProfile profile;
  if (auto grid = simulation.grid()) {
    const GridGeometry& g = *grid->geometry;
    const ConservedFields& f = *grid->conserved;
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const double r = std::hypot(g.x_center(i) - c[0], g.y_center(j) - c[1]);
        if (r >= cutoff) continue;
        error += std::abs(f.density[g.index(i, j)] - answer.density(r));
        weight += 1.0;  // equal cell areas
      }
    }
    profile = radial_density_profile(g, f, c, g.dx);
  } else {
    const ParticleView p = *simulation.particles();
    for (std::size_t i = 0; i < p.count; ++i) {
      if (!active(p, i)) continue;
      const double volume = p.mass[i] / p.density[i];
      const double r = std::hypot(p.position_x[i] - c[0], p.position_y[i] - c[1]);
      if (r >= cutoff) continue;
      error += volume * std::abs(p.density[i] - answer.density(r));
      weight += volume;
    }
    // Bins of the initial particle spacing, as the grid's are one cell.
    profile = sph::radial_density_profile(
        p, c, scene.sph.particle_spacing.value_or(scene.domain.cell_size));
  }
  if (weight > 0.0) errors.profile_l1 = error / weight / answer.ambient_density;
  errors.measured_radius = shock_radius(profile, answer.ambient_density);
  errors.shock_radius = std::abs(errors.measured_radius - answer.shock_radius) / answer.shock_radius;
  return errors;
}

}  // namespace blast
