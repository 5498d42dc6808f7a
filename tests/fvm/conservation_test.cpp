// Conservation to round-off (periodic box, closed reflecting box) and the symmetries of a
// centred blast.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "scene_builders.hpp"

using namespace blast;

namespace {

Scene boxed_blast(BoundaryKind boundary, int cells, long steps) {
  Scene s = testing::blast_scene(cells, 1.0, 1.0);
  s.regions[0].radius = 0.1;  // resolved charge: a strong but not point-like blast
  s.ambient = {1.0, 0.3, -0.2, 1e-2};
  s.domain.boundary = {boundary, boundary, boundary, boundary};
  s.time.max_steps = steps;
  return s;
}

double relative_change(double before, double after, double scale) {
  return std::abs(after - before) / scale;
}

}  // namespace

TEST_CASE("a periodic box conserves mass, momentum and energy to round-off", "[fvm][conservation]") {
  const Scene scene = boxed_blast(BoundaryKind::periodic, 64, 120);
  FvmSimulation simulation(scene);
  const Totals before = simulation.totals();
  const RunSummary summary = testing::run_to_end(scene, simulation);
  REQUIRE(summary.outcome.failure.empty());
  REQUIRE(summary.steps == 120);
  const Totals after = simulation.totals();
  const double momentum_scale = std::hypot(before.momentum_x, before.momentum_y);
  std::cout << "periodic box, 120 steps: relative changes mass "
            << relative_change(before.mass, after.mass, before.mass) << ", momentum "
            << relative_change(before.momentum_x, after.momentum_x, momentum_scale) << " "
            << relative_change(before.momentum_y, after.momentum_y, momentum_scale)
            << ", energy " << relative_change(before.energy, after.energy, before.energy) << "\n";
  CHECK(relative_change(before.mass, after.mass, before.mass) <= 1e-13);
  CHECK(relative_change(before.momentum_x, after.momentum_x, momentum_scale) <= 1e-13);
  CHECK(relative_change(before.momentum_y, after.momentum_y, momentum_scale) <= 1e-13);
  CHECK(relative_change(before.energy, after.energy, before.energy) <= 1e-13);
}

TEST_CASE("reflecting walls let no mass or energy through", "[fvm][conservation][boundary]") {
  Scene scene = boxed_blast(BoundaryKind::reflect, 64, 200);
  scene.ambient.velocity_x = scene.ambient.velocity_y = 0.0;
  FvmSimulation simulation(scene);
  const Totals before = simulation.totals();
  const RunSummary summary = testing::run_to_end(scene, simulation);
  REQUIRE(summary.outcome.failure.empty());
  const Totals after = simulation.totals();
  CHECK(relative_change(before.mass, after.mass, before.mass) <= 1e-13);
  CHECK(relative_change(before.energy, after.energy, before.energy) <= 1e-13);
}

TEST_CASE("a centred blast keeps its four-fold symmetry", "[fvm][symmetry]") {
  for (SlopeLimiter limiter : {SlopeLimiter::mc, SlopeLimiter::mc_fourth_order}) {
    Scene scene = boxed_blast(BoundaryKind::outflow, 64, 150);
    scene.ambient = {1.0, 0.0, 0.0, 1e-2};
    scene.fvm.limiter = limiter;
    FvmSimulation simulation(scene);
    const RunSummary summary = testing::run_to_end(scene, simulation);
    REQUIRE(summary.outcome.failure.empty());
    const GridGeometry& g = simulation.solver().geometry();
    const CellField& rho = simulation.solver().conserved().density;
    double diagonal = 0.0, mirror = 0.0, peak = 0.0;
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const double here = rho[g.index(i, j)];
        peak = std::max(peak, here);
        diagonal = std::max(diagonal, std::abs(here - rho[g.index(j, i)]));
        mirror = std::max(mirror, std::abs(here - rho[g.index(g.nx - 1 - i, j)]));
        mirror = std::max(mirror, std::abs(here - rho[g.index(i, g.ny - 1 - j)]));
      }
    }
    std::cout << "blast symmetry after 150 steps: diagonal " << diagonal << ", mirror "
              << mirror << " (peak density " << peak << ")\n";
    // x <-> y: the two sweeps do the same floating-point operations, so bit for bit.
    CHECK(diagonal == 0.0);
    // x -> -x: the Riemann solvers round differently for mirrored states; round-off only.
    CHECK(mirror <= 1e-12 * peak);
  }
}
