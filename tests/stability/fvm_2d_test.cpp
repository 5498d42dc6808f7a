// Hard 2D cases for the FVM (issue 8): Noh's implosion, a point blast with all its energy in one
// cell, Liska-Wendroff's Riemann configuration 3 and implosion test (exact diagonal symmetry),
// and a shock leaving the domain through an outflow side.
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>

#include "reference/sedov_taylor.hpp"
#include "run/fvm_simulation.hpp"
#include "run/probes.hpp"
#include "run/run_loop.hpp"

using namespace blast;

namespace {

Region box_region(std::array<double, 4> box, GasState state) {
  Region r;
  r.shape = RegionShape::box;
  r.box = box;
  r.state = state;
  return r;
}

/// max |rho(i, j) - rho(j, i)| over the grid.
double diagonal_asymmetry(const FvmSimulation& simulation) {
  const GridGeometry& g = simulation.solver().geometry();
  const CellField& rho = simulation.solver().conserved().density;
  double worst = 0.0;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      worst = std::max(worst, std::abs(rho[g.index(i, j)] - rho[g.index(j, i)]));
  return worst;
}

}  // namespace

TEST_CASE("Noh's cylindrical implosion: post-shock density 16 away from the origin",
          "[stability][fvm]") {
  // Noh (1987): gamma 5/3, rho 1, v = -r/|r|, p ~ 0; the shock moves out at 1/3 and the
  // shocked gas has rho = ((gamma+1)/(gamma-1))^2 = 16. One quadrant, reflecting axes.
  Scene scene;
  scene.name = "noh";
  scene.gamma = 5.0 / 3.0;
  scene.domain.cell_size = 1.0 / 100;
  scene.domain.boundary = {BoundaryKind::reflect, BoundaryKind::outflow, BoundaryKind::reflect,
                           BoundaryKind::outflow};
  scene.ambient = {1.0, 0.0, 0.0, 1e-6};
  scene.time.end_time = 0.6;
  // The inflow's internal energy is 2e-6 of its kinetic energy. At the default CFL 0.8 the
  // CTU update drives it negative in the cold inflow after ~66 steps (measured: p = -8e-9 at
  // r = 1.01, caught by the health check); CTU is stable but not positivity-preserving there.
  // CFL 0.4 keeps it positive. (An a-posteriori first-order fallback is the lasting fix.)
  scene.fvm.cfl = 0.4;
  FvmSimulation simulation(scene);
  const GridGeometry& g = simulation.solver().geometry();
  ConservedFields& u = simulation.solver().conserved();
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const double x = g.x_center(i), y = g.y_center(j), r = std::hypot(x, y);
      const std::size_t k = g.index(i, j);
      u.momentum_x[k] = -x / r;
      u.momentum_y[k] = -y / r;
      u.energy[k] = 1e-6 / (scene.gamma - 1.0) + 0.5;
    }
  }
  const RunSummary summary = run_simulation(scene, simulation, {});
  INFO(summary.outcome.failure);
  REQUIRE(summary.outcome.completed);
  // Mean density in the shocked ring 0.06 < r < 0.16 (the shock is at r = 0.2; the first cells
  // around the origin suffer the usual wall heating and are left out).
  const RadialProfile profile = radial_density_profile(g, u, {0.0, 0.0}, 0.02);
  double sum = 0.0;
  int bins = 0;
  for (std::size_t b = 0; b < profile.radius.size(); ++b) {
    if (profile.radius[b] > 0.06 && profile.radius[b] < 0.16) {
      sum += profile.density[b];
      ++bins;
    }
  }
  const double plateau = sum / bins;
  std::cout << "Noh: post-shock density " << plateau << " (exact 16), " << summary.steps
            << " steps\n";
  CHECK(std::abs(plateau - 16.0) / 16.0 < 0.10);
}

TEST_CASE("a point blast with its energy in a single cell stays physical", "[stability][fvm]") {
  Scene scene;
  scene.name = "sedov-one-cell";
  scene.domain.cell_size = 1.0 / 65;  // 65 cells: one cell sits exactly at the centre
  scene.ambient = {1.0, 0.0, 0.0, 1e-5};
  Region cell = box_region({32.0 / 65, 33.0 / 65, 32.0 / 65, 33.0 / 65}, {1.0, 0.0, 0.0, 1.0});
  cell.state.pressure = (1.4 - 1.0) * 1.0 / (1.0 / (65.0 * 65.0));  // E = 1 in one cell
  scene.regions.push_back(cell);
  scene.time.end_time = 0.05;
  FvmSimulation simulation(scene);
  const RunSummary summary = run_simulation(scene, simulation, {});
  REQUIRE(summary.outcome.completed);
  const GridGeometry& g = simulation.solver().geometry();
  const double radius = shock_radius(
      radial_density_profile(g, simulation.solver().conserved(), {0.5, 0.5}, g.dx), 1.0);
  const double exact = sedov_taylor_radius(1.0, 1.0, 0.05, 1.4);
  std::cout << "single-cell Sedov: radius " << radius << ", Sedov-Taylor " << exact << "\n";
  CHECK(std::abs(radius - exact) / exact < 0.05);
  CHECK(diagonal_asymmetry(simulation) == 0.0);
}

TEST_CASE("Liska-Wendroff configuration 3 keeps exact diagonal symmetry", "[stability][fvm]") {
  Scene scene;
  scene.name = "riemann2d-3";
  scene.domain.cell_size = 1.0 / 100;
  scene.ambient = {0.138, 1.206, 1.206, 0.029};  // lower left
  scene.regions.push_back(box_region({0.8, 1.0, 0.8, 1.0}, {1.5, 0.0, 0.0, 1.5}));
  scene.regions.push_back(box_region({0.0, 0.8, 0.8, 1.0}, {0.5323, 1.206, 0.0, 0.3}));
  scene.regions.push_back(box_region({0.8, 1.0, 0.0, 0.8}, {0.5323, 0.0, 1.206, 0.3}));
  scene.time.end_time = 0.4;
  FvmSimulation simulation(scene);
  const RunSummary summary = run_simulation(scene, simulation, {});
  REQUIRE(summary.outcome.completed);
  CHECK(diagonal_asymmetry(simulation) == 0.0);
}

TEST_CASE("Liska-Wendroff implosion in a reflecting box keeps exact diagonal symmetry",
          "[stability][fvm]") {
  Scene scene;
  scene.name = "implosion";
  scene.domain.x_max = scene.domain.y_max = 0.3;
  scene.domain.cell_size = 0.3 / 100;
  scene.domain.boundary = {BoundaryKind::reflect, BoundaryKind::reflect, BoundaryKind::reflect,
                           BoundaryKind::reflect};
  scene.ambient = {1.0, 0.0, 0.0, 1.0};
  Region corner;
  corner.shape = RegionShape::half_plane;  // x + y < 0.15
  corner.point = {0.075, 0.075};
  corner.normal = {-std::sqrt(0.5), -std::sqrt(0.5)};
  corner.state = {0.125, 0.0, 0.0, 0.14};
  scene.regions.push_back(corner);
  scene.time.end_time = 0.6;
  FvmSimulation simulation(scene);
  const Totals before = simulation.totals();
  const RunSummary summary = run_simulation(scene, simulation, {});
  REQUIRE(summary.outcome.completed);
  CHECK(diagonal_asymmetry(simulation) == 0.0);
  // A closed box: mass and energy stay to round-off.
  const Totals after = simulation.totals();
  CHECK(std::abs(after.mass - before.mass) <= 1e-13 * before.mass);
  CHECK(std::abs(after.energy - before.energy) <= 1e-13 * before.energy);
}

TEST_CASE("a shock leaves through an outflow side without reflecting", "[stability][fvm]") {
  // Sod to t = 0.4: the shock (speed 1.752) leaves x = 1 at t = 0.285. Behind it the gas must
  // stay at the exact post-shock state, rho = 0.26557, p = 0.30313, u = 0.92745 (Toro 4.3.3):
  // a reflection off the outflow side would disturb it.
  Scene scene;
  scene.name = "sod-out";
  scene.domain.cell_size = 1.0 / 200;
  scene.domain.y_max = 4.0 / 200;
  scene.ambient = {1.0, 0.0, 0.0, 1.0};
  Region right;
  right.shape = RegionShape::half_plane;
  right.point = {0.5, 0.0};
  right.normal = {1.0, 0.0};
  right.state = {0.125, 0.0, 0.0, 0.1};
  scene.regions.push_back(right);
  scene.fvm.limiter = SlopeLimiter::mc;
  scene.time.end_time = 0.4;
  FvmSimulation simulation(scene);
  const RunSummary summary = run_simulation(scene, simulation, {});
  REQUIRE(summary.outcome.completed);
  const GridGeometry& g = simulation.solver().geometry();
  const auto& u = simulation.solver().conserved();
  for (int i = g.nx - 20; i < g.nx; ++i) {  // x in [0.9, 1]: behind the contact (x = 0.871)
    const std::size_t k = g.index(i, 1);
    const Primitive q = simulation.gas().to_primitive(
        {u.density[k], u.momentum_x[k], u.momentum_y[k], u.energy[k]});
    INFO("cell " << i);
    CHECK(q.density == Approx(0.26557).epsilon(0.02));
    CHECK(q.pressure == Approx(0.30313).epsilon(0.02));
    CHECK(q.velocity_x == Approx(0.92745).epsilon(0.02));
  }
}
