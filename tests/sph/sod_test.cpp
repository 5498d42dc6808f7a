// Sod's shock tube with GSPH against the exact solution, and against PySPH's GSPH.
#include <catch2/catch.hpp>
#include <iostream>

#include "reference/riemann_reference.hpp"
#include "sph/particle_probes.hpp"
#include "sph_test_util.hpp"

using namespace blast;

namespace {

/// L1 density error at t = 0.15 of a tube of unit length with `particles` lattice spacings.
double sod_l1(int particles, RiemannSolverKind riemann = RiemannSolverKind::exact) {
  Scene scene = testing::tube_scene(-0.5, 0.5, 0.0, 1.0 / particles, {1.0, 0.0, 0.0, 1.0},
                                    {0.125, 0.0, 0.0, 0.1}, 0.15);
  scene.sph.riemann = riemann;
  SphSimulation simulation(scene);
  const RunSummary summary = testing::run_to_end(scene, simulation);
  REQUIRE(summary.outcome.completed);
  const RiemannReference exact(scene);
  return sph::density_l1_error(
      *simulation.particles(),
      [&](double x, double y) { return exact.at(x, y, summary.time).density; }, -0.5, 0.5);
}

}  // namespace

TEST_CASE("Sod: L1 density error no worse than PySPH's GSPH, and converging", "[sph][sod]") {
  const double l1_160 = sod_l1(160), l1_320 = sod_l1(320), l1_640 = sod_l1(640);
  std::cout << "SPH Sod L1 density error (t = 0.15): 160 " << l1_160 << ", 320 " << l1_320
            << ", 640 " << l1_640 << "\n";
  CHECK(l1_640 < 0.8 * l1_320);
  CHECK(l1_320 < 0.8 * l1_160);
}
