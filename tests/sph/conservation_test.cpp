// Conservation: in a periodic box GSPH conserves mass, momentum and total energy to round-off
// (each pair is evaluated once and applied with opposite signs, and the Euler step with the
// time-centred velocity conserves energy exactly); reflecting walls keep every particle in and
// conserve energy to round-off as well.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <vector>
#include <iostream>

#include "sph_test_util.hpp"

using namespace blast;

namespace {

/// A resolved blast in a moving gas, in a box of `cells` x `cells` particles.
Scene boxed_blast(BoundaryKind boundary, int cells, long steps) {
  Scene s;
  s.name = "box";
  s.method = Method::sph;
  s.domain.cell_size = 1.0 / cells;
  s.domain.boundary = {boundary, boundary, boundary, boundary};
  s.ambient = {1.0, 0.3, -0.2, 1e-2};
  Region charge;
  charge.shape = RegionShape::circle;
  charge.center = {0.5, 0.45};
  charge.radius = 0.15;
  charge.state = {2.0, 0.0, 0.0, 1.0};
  s.regions.push_back(charge);
  s.time.end_time = 100.0;  // the step count ends the run
  s.time.max_steps = steps;
  return s;
}

std::vector<double> sorted_masses(const ParticleView& p) {
  std::vector<double> masses(p.mass, p.mass + p.count);
  std::sort(masses.begin(), masses.end());
  return masses;
}

double relative(double before, double after, double scale) {
  return std::abs(after - before) / scale;
}

}  // namespace

TEST_CASE("a periodic box conserves mass, momentum and energy to round-off",
          "[sph][conservation]") {
  for (RiemannSolverKind riemann : {RiemannSolverKind::exact, RiemannSolverKind::hllc}) {
    Scene scene = boxed_blast(BoundaryKind::periodic, 32, 60);
    scene.sph.riemann = riemann;
    SphSimulation simulation(scene);
    const Totals before = simulation.totals();
    const std::vector<double> masses_before = sorted_masses(*simulation.particles());
    const RunSummary summary = testing::run_to_end(scene, simulation);
    REQUIRE(summary.outcome.failure.empty());
    REQUIRE(summary.steps == 60);
    const Totals after = simulation.totals();
    const double momentum_scale = std::hypot(before.momentum_x, before.momentum_y);
    std::cout << "SPH periodic box, 60 steps: relative changes mass "
              << relative(before.mass, after.mass, before.mass) << ", momentum "
              << relative(before.momentum_x, after.momentum_x, momentum_scale) << " "
              << relative(before.momentum_y, after.momentum_y, momentum_scale) << ", energy "
              << relative(before.energy, after.energy, before.energy) << "\n";
    // Every particle keeps its mass to the bit; the total may differ in the last bit only
    // because the solver reorders particles (cut charge squares have masses of every size).
    CHECK(sorted_masses(*simulation.particles()) == masses_before);
    CHECK(relative(before.mass, after.mass, before.mass) <= 1e-15);
    CHECK(relative(before.momentum_x, after.momentum_x, momentum_scale) <= 1e-13);
    CHECK(relative(before.momentum_y, after.momentum_y, momentum_scale) <= 1e-13);
    CHECK(relative(before.energy, after.energy, before.energy) <= 1e-13);
    // The blast did something: the flow is far from its initial state.
    const ParticleView p = *simulation.particles();
    double largest_speed_change = 0.0;
    for (std::size_t i = 0; i < p.count; ++i) {
      largest_speed_change =
          std::max(largest_speed_change, std::hypot(p.velocity_x[i] - 0.3, p.velocity_y[i] + 0.2));
    }
    CHECK(largest_speed_change > 0.1);
  }
}

TEST_CASE("reflecting walls keep every particle in the box", "[sph][conservation][boundary]") {
  Scene scene = boxed_blast(BoundaryKind::reflect, 32, 80);
  scene.ambient.velocity_x = scene.ambient.velocity_y = 0.0;
  SphSimulation simulation(scene);
  const Totals before = simulation.totals();
  const RunSummary summary = testing::run_to_end(scene, simulation);
  REQUIRE(summary.outcome.failure.empty());
  const Totals after = simulation.totals();
  const ParticleView p = *simulation.particles();
  CHECK(p.count == 32u * 32u);
  CHECK(after.mass == before.mass);
  for (std::size_t i = 0; i < p.count; ++i) {
    REQUIRE(p.position_x[i] >= 0.0);
    REQUIRE(p.position_x[i] <= 1.0);
    REQUIRE(p.position_y[i] >= 0.0);
    REQUIRE(p.position_y[i] <= 1.0);
  }
  // A ghost takes no reaction, but the pair (i, mirror of k) is the mirror image of the pair
  // (k, mirror of i): their work cancels, so the walls conserve energy to round-off too.
  std::cout << "SPH reflecting box, 80 steps: relative energy change "
            << relative(before.energy, after.energy, before.energy) << "\n";
  CHECK(relative(before.energy, after.energy, before.energy) < 1e-12);
}
