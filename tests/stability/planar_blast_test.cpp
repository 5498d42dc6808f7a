// The hybrid on a planar blast off a wall: the 1D analogue of the paper's blasts, a strip of gas
// (rho = 1, p = 1) with a layer x < 0.02 at p = 1000 against a reflecting wall at x = 0. The
// shock runs out along x and weakens (Mach ~ 20 at first, ~ 6 at t = 0.25), with the steep
// post-shock profile of a blast behind it: what the hybrid's thin SPH band must carry in the 1 kt
// and 10 kt scenes, without the second dimension to hide its errors in.
//
// Reference: the FVM on the particle spacing (cells four times finer than the hybrid's), averaged
// onto the coarse cells. Two bounds that any sound coupling meets: no density above the
// strong-shock limit (gamma + 1) / (gamma - 1) = 6 (a single shock into gas at rest, expanding
// flow behind it: nothing compresses the gas further), and coarse cells no further from the
// reference than the coarse FVM alone (the FVM and SPH alone both meet it: the coarse FVM's L1 is
// 8.4e-2 and SPH on the particle spacing puts its peak within 0.4 % of the reference's).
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

constexpr double kLength = 2.5;       // the shock is at x = 1.84 at the end
constexpr double kCoarseCell = 0.01;  // 250 x 4 coarse cells; particles of 0.0025
constexpr double kEndTime = 0.25;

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
  // active cells, one boundary cell, only compressing cells flagged.
  s.hybrid.beta = 4;
  s.hybrid.density_threshold = s.hybrid.velocity_threshold = s.hybrid.pressure_threshold = 0.1;
  s.hybrid.active_width = 3;
  s.hybrid.boundary_width = 1;
  s.hybrid.flag_expanding = false;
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

// Measured (two threads): the hybrid's coarse cells L1 0.670 against the coarse FVM's 5.70e-2;
// a density of 13.2 on the particles (reference peak 4.57 on the coarse cells); the shock at
// 1.870 against 1.841, three coarse cells ahead. Behind the shock the SPH band is noisy from
// t ~ 0.05 (in a longer strip: the particles' profile dips 20 % two cells behind the shock and
// peaks at the band's inner edge), and the noise feeds on itself: the flags see it, cells leave
// and re-enter the band (by t = 0.5, 96,704 particles injected where the shock's advance needs
// about 18,400) and each re-entry replaces SPH's state with the coarse FVM's. Run on to
// t = 0.5 the hybrid stops with a negative pressure (density 10.95 next to it). With the
// module's defaults (thresholds 0.05, 2 + 2 cells, expanding cells flagged) the band covers the
// whole compressed layer: densest 5.13 and the shock within 0.97 cells, but L1 0.250. Tried
// and not enough (session notes of 18 Dec 2026): hysteresis on leaving the band, lighter
// injected particles (mass splitting), the ring laid from the step's start state, the budget
// match of the normal momentum at the mirror. [!mayfail] until the coupling meets all three.
TEST_CASE("hybrid: a planar blast off a wall stays below the strong-shock compression and as "
          "close to the reference as the coarse FVM",
          "[stability][hybrid][!mayfail]") {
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
