// Sod's shock tube on x and on y against the exact Riemann solution (Toro, sec. 4.3.3).
#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

#include "reference/riemann_reference.hpp"
#include "scene_builders.hpp"

using namespace blast;
using blast::testing::run_to_end;
using blast::testing::sod_scene;

namespace {

struct SodResult {
  double l1 = 0.0;
  std::vector<double> density;  ///< interior cells along the tube
};

SodResult run_sod(int cells, bool along_x, SlopeLimiter limiter = SlopeLimiter::mc) {
  const Scene scene = sod_scene(cells, along_x, limiter);
  FvmSimulation simulation(scene);
  const RunSummary summary = run_to_end(scene, simulation);
  REQUIRE(summary.outcome.completed);
  REQUIRE(summary.time == scene.time.end_time);
  const GridGeometry& g = simulation.solver().geometry();
  const ConservedFields& u = simulation.solver().conserved();
  SodResult result;
  result.l1 = density_l1_error(scene, g, u, summary.time);
  // Every row (column) across the tube, concatenated in the tube's own (along, across) order.
  const int along = along_x ? g.nx : g.ny, across = along_x ? g.ny : g.nx;
  for (int b = 0; b < across; ++b) {
    for (int a = 0; a < along; ++a) {
      result.density.push_back(u.density[along_x ? g.index(a, b) : g.index(b, a)]);
    }
  }
  return result;
}

}  // namespace

TEST_CASE("Sod along x and along y give bit-identical results", "[fvm][sod]") {
  for (SlopeLimiter limiter : {SlopeLimiter::mc, SlopeLimiter::mc_fourth_order}) {
    const SodResult x = run_sod(128, true, limiter);
    const SodResult y = run_sod(128, false, limiter);
    REQUIRE(x.density.size() == y.density.size());
    for (std::size_t k = 0; k < x.density.size(); ++k) REQUIRE(x.density[k] == y.density[k]);
  }
}

TEST_CASE("Sod density error is second-order small and converges", "[fvm][sod]") {
  // L1 = mean |rho - rho_exact| over the tube at t = 0.2. Measured with this scheme (MC limiter,
  // HLLC, CFL 0.8, flattening and artificial viscosity on): 7.97e-3 at 64 cells, 3.93e-3 at 128,
  // 2.01e-3 at 256. The bound at 128 cells leaves 25% of headroom.
  const double l1_64 = run_sod(64, true).l1;
  const double l1_128 = run_sod(128, true).l1;
  const double l1_256 = run_sod(256, true).l1;
  std::cout << "Sod L1 density error: 64 " << l1_64 << ", 128 " << l1_128 << ", 256 " << l1_256
            << "\n";
  CHECK(l1_128 < 5.0e-3);
  // Discontinuities limit the order to ~1 in L1 (shock) and ~1/2 (contact): demand a real drop.
  CHECK(l1_128 < 0.7 * l1_64);
  CHECK(l1_256 < 0.7 * l1_128);
}
