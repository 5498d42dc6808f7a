// The paper's 1 kt charge in particles (Myers et al. 2024, Table 1: r = 0.288 m, rho = 1000 kg/m^3,
// p = 2.11e13 Pa in air at 1.225 kg/m^3 and 102 kPa, 20 cm particles): a pressure ratio of 2e8 and
// a mass ratio of 800 between neighbouring particles of the lattice. With h from a mass-weighted
// pilot density (Eq. 19 as PySPH sums it) the air particles next to the charge had h flipping
// between 0.035 m and 0.19 m every step and a negative energy after about 10 steps, whatever the
// time step (sim/sph/density.hpp); the charge particles' h grew by 1.6x every step. 256 active
// particles in a 3.2 m box.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

#include "run/run_loop.hpp"
#include "sph/gsph_solver.hpp"
#include "sph/lattice.hpp"
#include "sph/sph_simulation.hpp"

using namespace blast;

namespace {

/// `walls`: reflecting walls (mirror ghosts); else outflow sides with 9 frozen layers, as the
/// reported scene.
Scene charge_scene(bool walls) {
  Scene s;
  s.name = "sph-1kt-charge";
  s.method = Method::sph;
  s.gamma = 1.4;
  s.domain.x_min = s.domain.y_min = -1.6;
  s.domain.x_max = s.domain.y_max = 1.6;
  s.domain.cell_size = 0.2;
  const BoundaryKind side = walls ? BoundaryKind::reflect : BoundaryKind::outflow;
  s.domain.boundary = {side, side, side, side};
  s.ambient = {1.225, 0.0, 0.0, 102000.0};
  Region charge;
  charge.shape = RegionShape::circle;
  charge.center = {0.0, 0.0};
  charge.radius = 0.288;
  charge.state = {1000.0, 0.0, 0.0, 2.11e13};
  s.regions.push_back(charge);
  return s;
}

double total_energy(const sph::GsphSolver& solver) {
  const sph::ParticleArrays& p = solver.particles();
  double sum = 0.0;
  for (std::size_t i = 0; i < solver.real_count(); ++i) {
    sum += p.mass[i] * (p.energy[i] + 0.5 * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]));
  }
  return sum;
}

}  // namespace

TEST_CASE("SPH 1 kt charge at 20 cm: smooth h and positive states at a fixed small step",
          "[stability][sph]") {
  // The reported failure: fixed dt = 2.5e-10 s, non-physical after 8 steps here (a negative
  // pressure at (-0.3, 0.5), density 11), with outflow sides as the reported scene.
  const Scene s = charge_scene(false);
  sph::GsphSolver solver(sph::make_lattice(s), sph_box(s), IdealGas{s.gamma}, s.sph);
  REQUIRE(solver.real_count() == 256 + 900);  // 9 frozen layers around
  const double energy0 = total_energy(solver);
  std::map<std::int64_t, double> previous_h;
  double worst_h_jump = 0.0, smallest_h = 1e30;
  for (int step = 0; step <= 60; ++step) {
    const sph::ParticleArrays& p = solver.particles();
    for (std::size_t i = 0; i < solver.real_count(); ++i) {
      INFO("step " << step << ", particle " << p.id[i] << " at (" << p.x[i] << ", " << p.y[i]
                   << "): h " << p.h[i] << ", density " << p.density[i] << ", energy "
                   << p.energy[i]);
      REQUIRE(p.energy[i] > 0.0);
      REQUIRE(p.pressure[i] > 0.0);
      REQUIRE(std::isfinite(p.vx[i]));
      smallest_h = std::min(smallest_h, p.h[i]);
      const auto seen = previous_h.find(p.id[i]);
      if (seen != previous_h.end()) {
        worst_h_jump = std::max(worst_h_jump, std::abs(p.h[i] / seen->second - 1.0));
      }
      previous_h[p.id[i]] = p.h[i];
    }
    if (step < 60) solver.advance(2.5e-10);
  }
  const double energy_change = std::abs(total_energy(solver) / energy0 - 1.0);
  std::cout << "SPH 1 kt charge, 60 steps of 2.5e-10 s: largest step-to-step change of h "
            << worst_h_jump << ", smallest h " << smallest_h << ", relative energy change "
            << energy_change << "\n";
  // The particles move about 1e-3 m in these steps: h follows them, it does not flip (the
  // failure: factors of 5 every step).
  CHECK(worst_h_jump < 0.01);
  // h = 1.5 dx on the lattice; it used to fall to 0.035 m next to the charge.
  CHECK(smallest_h > 0.25);
  // Not exact: the frozen layers do work on the active particles (none reaches them yet).
  CHECK(energy_change < 1e-9);
}

TEST_CASE("SPH 1 kt charge at 20 cm: runs with the CFL step through reflections off the walls",
          "[stability][sph]") {
  // Cylindrical blast of E = 1.4e13 J/m: R = (E t^2 / rho)^(1/4) reaches the walls (1.6 m) at
  // about 8e-7 s; by 1e-5 s the shock has crossed the box back and forth several times.
  Scene s = charge_scene(true);
  s.time.end_time = 1e-5;
  SphSimulation simulation(s);
  const Totals before = simulation.totals();
  const RunSummary summary = run_simulation(s, simulation, {});
  INFO(summary.outcome.failure);
  REQUIRE(summary.outcome.completed);
  const Totals after = simulation.totals();
  std::cout << "SPH 1 kt charge, CFL step to 1e-5 s: " << summary.steps
            << " steps, relative energy change " << std::abs(after.energy / before.energy - 1.0)
            << "\n";
  CHECK(std::abs(after.energy / before.energy - 1.0) < 1e-12);
}
