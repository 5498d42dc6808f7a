// The hybrid on a planar blast off a wall: the 1D analogue of the paper's blasts, a strip of gas
// (rho = 1, p = 1) with a layer x < 0.02 at p = 1000 against a reflecting wall at x = 0. The
// shock runs out along x and weakens (Mach ~ 20 at first, ~ 4.5 at t = 0.5), with the steep
// post-shock profile of a blast behind it: what the hybrid's thin SPH band must carry in the 1 kt
// and 10 kt scenes, without the second dimension to hide its errors in.
//
// Reference: the FVM on the particle spacing (cells four times finer than the hybrid's), averaged
// onto the coarse cells. Three checks that a sound coupling meets: no density above the
// strong-shock limit (gamma + 1) / (gamma - 1) = 6 (a single shock into gas at rest, expanding
// flow behind it: nothing compresses the gas further), coarse cells no further from the
// reference than the coarse FVM alone, and the shock within one coarse cell of the reference's.
// (SPH alone on the particle spacing, measured in a longer strip at t = 0.25: peak within 0.4 %
// of the reference's, shock 1.3 % behind.)
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "hybrid/hybrid_simulation.hpp"
#include "run/fvm_simulation.hpp"
#include "run/run_loop.hpp"
#include "stability_checks.hpp"

using namespace blast;
using namespace blast::stability;

namespace {

constexpr double kLength = 3.5;       // the shock is at x = 2.96 at the end
constexpr double kCoarseCell = 0.01;  // 350 x 4 coarse cells; particles of 0.0025
constexpr double kEndTime = 0.5;

Scene planar_blast(Method method, double cell_size) {
  Scene s;
  s.name = "planar-blast";
  s.method = method;
  s.gamma = 1.4;
  s.domain.x_max = kLength;
  s.domain.y_max = 4 * cell_size;
  s.domain.cell_size = cell_size;
  s.domain.boundary = {BoundaryKind::reflect, BoundaryKind::outflow, BoundaryKind::periodic,
                       BoundaryKind::periodic};
  s.ambient = {1.0, 0.0, 0.0, 1.0};
  Region charge;
  charge.shape = RegionShape::half_plane;
  charge.point = {0.02, 0.0};
  charge.normal = {-1.0, 0.0};
  charge.state = {1.0, 0.0, 0.0, 1000.0};
  s.regions.push_back(charge);
  s.fvm.limiter = SlopeLimiter::mc_fourth_order;
  // The blast scenes' coupling (scenes/blast-1kt-hybrid.toml): normalised thresholds 0.1, three
  // active cells, one boundary cell, only compressing cells flagged, no hold of leaving cells
  // (with the default hold_fraction of 0.5: L1 0.0545, the shock at 2.96575).
  s.hybrid.beta = 4;
  s.hybrid.density_threshold = s.hybrid.velocity_threshold = s.hybrid.pressure_threshold = 0.1;
  s.hybrid.active_width = 3;
  s.hybrid.boundary_width = 1;
  s.hybrid.flag_expanding = false;
  s.hybrid.hold_fraction = 0.0;
  s.time.end_time = kEndTime;
  return s;
}

/// Mean density of each column of cells, [nx].
std::vector<double> column_densities(const GridGeometry& g, const ConservedFields& u) {
  std::vector<double> column(static_cast<std::size_t>(g.nx), 0.0);
  for (int i = 0; i < g.nx; ++i) {
    for (int j = 0; j < g.ny; ++j) column[static_cast<std::size_t>(i)] += u.density[g.index(i, j)];
    column[static_cast<std::size_t>(i)] /= g.ny;
  }
  return column;
}

/// The first x from the right where the column density reaches 2 (ambient 1, peak 4.7),
/// interpolated between column centres.
double shock_position(const std::vector<double>& column, double dx) {
  for (std::size_t i = column.size() - 1; i > 0; --i) {
    if (column[i - 1] > 2.0 && column[i] <= 2.0) {
      const double t = (column[i - 1] - 2.0) / (column[i - 1] - column[i]);
      return (static_cast<double>(i) - 0.5 + t) * dx;
    }
  }
  return 0.0;
}

std::vector<double> run_fvm(double cell_size) {
  const Scene s = planar_blast(Method::fvm, cell_size);
  FvmSimulation fvm(s);
  const RunSummary summary = run_simulation(s, fvm, {});
  REQUIRE(summary.outcome.completed);
  return column_densities(fvm.solver().geometry(), fvm.solver().conserved());
}

}  // namespace

// Measured (two threads) at t = 0.5: the hybrid's coarse cells L1 5.37e-2 against the coarse
// FVM's 7.35e-2; densest particle 4.35 (reference peak 4.15 on the coarse cells); the shock at
// 2.96477 against 2.96377. (Before the conservative deposit's mass correction carried momentum
// and energy with it, HybridSimulation::match_fvm_budget: 6.01e-2, 4.41, 2.96378; then at
// t = 0.25, x in [0, 2.5]: 5.62e-2 against 5.70e-2, 4.87, 0.2 cells behind.)
// This test was written failing: before the particles kept their places from one FVM step to
// the next (HybridSimulation::update_particles), with the boundary ring laid anew on the
// lattice every step and re-entering cells laid anew from the coarse FVM, at t = 0.25 the L1
// was 0.670, particles reached 13.2 and the shock ran three cells ahead, and the run stopped
// with a negative pressure just after t = 0.5 (in a strip of length 4). (With the module's
// defaults then, thresholds 0.05, 2 + 2 cells, expanding cells flagged, at t = 0.25: densest
// 5.13, 0.97 cells ahead, L1 0.250.)
TEST_CASE("hybrid: a planar blast off a wall stays below the strong-shock compression and as "
          "close to the reference as the coarse FVM",
          "[stability][hybrid]") {
  const double spacing = kCoarseCell / 4;
  const std::vector<double> fine = run_fvm(spacing);
  const std::vector<double> coarse_fvm = run_fvm(kCoarseCell);
  // The reference on the coarse cells: each is four fine columns.
  std::vector<double> reference(coarse_fvm.size(), 0.0);
  for (std::size_t i = 0; i < reference.size(); ++i) {
    for (std::size_t k = 0; k < 4; ++k) reference[i] += 0.25 * fine[4 * i + k];
  }

  const Scene s = planar_blast(Method::hybrid, kCoarseCell);
  HybridSimulation hybrid(s);
  const RunSummary summary = run_simulation(s, hybrid, {});
  INFO(summary.outcome.failure);
  REQUIRE(summary.outcome.completed);
  require_physical(hybrid);
  const GridView grid = *hybrid.grid();
  const std::vector<double> cells = column_densities(*grid.geometry, *grid.conserved);

  auto l1 = [&](const std::vector<double>& column) {
    double sum = 0.0;
    for (std::size_t i = 0; i < column.size(); ++i) sum += std::abs(column[i] - reference[i]);
    return sum * kCoarseCell;
  };
  double densest = *std::max_element(cells.begin(), cells.end());
  if (const auto p = hybrid.particles()) {
    for (std::size_t n = 0; n < p->count; ++n) densest = std::max(densest, p->density[n]);
  }
  const double reference_shock = shock_position(reference, kCoarseCell);
  const double hybrid_shock = shock_position(cells, kCoarseCell);
  std::cout << "planar blast at t = " << kEndTime << ": L1 density of the coarse cells, hybrid "
            << l1(cells) << ", coarse FVM " << l1(coarse_fvm) << "; densest cell or particle "
            << densest << " (reference peak "
            << *std::max_element(reference.begin(), reference.end()) << "); shock at "
            << hybrid_shock << " (reference " << reference_shock << ")\n";
  CHECK(densest <= (s.gamma + 1.0) / (s.gamma - 1.0));
  CHECK(l1(cells) <= l1(coarse_fvm));
  CHECK(std::abs(hybrid_shock - reference_shock) <= kCoarseCell);
}
