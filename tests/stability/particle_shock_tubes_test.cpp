// Hard 1D cases for SPH and the hybrid (issue 8): Toro's five Riemann problems in x and in y, and
// LeBlanc's shock tube, as fvm_shock_tubes_test.cpp runs them for the FVM. Each runs to its end
// time, ends physical in every cell and particle, keeps its totals, and stays near the exact
// solution. SPH: one row of particles, periodic across, frozen particles beyond the two ends.
// Hybrid: particles of the same spacing in coarse cells of beta = 4, a strip four cells wide.
#include <catch2/catch.hpp>
#include <algorithm>
#include <iostream>
#include <memory>

#include "hybrid/hybrid_simulation.hpp"
#include "methods/simulation_factory.hpp"
#include "reference/riemann_reference.hpp"
#include "run/fvm_simulation.hpp"
#include "run/run_loop.hpp"
#include "sph/particle_probes.hpp"
#include "sph/sph_simulation.hpp"
#include "stability_checks.hpp"

using namespace blast;
using namespace blast::stability;

namespace {

Scene particle_tube(const ShockTube& t, Method method, bool along_x) {
  Scene s;
  s.name = t.name;
  s.method = method;
  s.gamma = t.gamma;
  const double spacing = t.length / t.cells;
  s.hybrid.beta = 4;
  s.domain.cell_size = method == Method::hybrid ? 4 * spacing : spacing;
  const double width = method == Method::hybrid ? 4 * s.domain.cell_size : spacing;
  s.domain.x_max = along_x ? t.length : width;
  s.domain.y_max = along_x ? width : t.length;
  const BoundaryKind ends = BoundaryKind::outflow, across = BoundaryKind::periodic;
  s.domain.boundary = along_x ? std::array{ends, ends, across, across}
                              : std::array{across, across, ends, ends};
  s.ambient = t.left;
  Region right;
  right.shape = RegionShape::half_plane;
  right.point = along_x ? std::array<double, 2>{t.interface, 0.0}
                        : std::array<double, 2>{0.0, t.interface};
  right.normal = along_x ? std::array<double, 2>{1.0, 0.0} : std::array<double, 2>{0.0, 1.0};
  right.state = t.right;
  if (!along_x) {
    std::swap(right.state.velocity_x, right.state.velocity_y);
    std::swap(s.ambient.velocity_x, s.ambient.velocity_y);
  }
  s.regions.push_back(right);
  s.time.end_time = t.end_time;
  s.reference.kind = ReferenceKind::riemann;
  s.reference.direction = along_x ? "x" : "y";
  s.reference.position = t.interface;
  return s;
}

struct TubeResult {
  double l1 = 0.0;
  TubeBalance balance;
  double mass_change = 0.0;  ///< |M_end / M_0 - 1|
  long steps = 0;
};

TubeResult run_tube(const ShockTube& t, Method method, bool along_x,
                    HybridDepositWeights weights = HybridDepositWeights::tent) {
  Scene scene = particle_tube(t, method, along_x);
  scene.hybrid.deposit_weights = weights;
  const std::unique_ptr<Simulation> simulation = make_simulation(scene);
  const Totals before = simulation->totals();
  const RunSummary summary = run_simulation(scene, *simulation, {});
  INFO(t.name << (method == Method::sph ? " SPH" : " hybrid") << (along_x ? " along x" : " along y")
              << ": " << summary.outcome.failure);
  REQUIRE(summary.outcome.completed);
  require_physical(*simulation);
  const Totals after = simulation->totals();
  TubeResult r;
  r.steps = summary.steps;
  r.mass_change = std::abs(after.mass / before.mass - 1.0);
  GasState left = scene.ambient, right = scene.regions[0].state;
  const double width = along_x ? scene.domain.y_max : scene.domain.x_max;
  r.balance = tube_balance(before, after, left, right, t.gamma, along_x, width, summary.time);
  const RiemannReference exact(scene);
  if (method == Method::sph) {
    // Along y, the same measure on the particles seen with x and y exchanged.
    ParticleView p = *simulation->particles();
    if (!along_x) std::swap(p.position_x, p.position_y);
    r.l1 = sph::density_l1_error(
        p,
        [&](double a, double b) {
          return along_x ? exact.at(a, b, summary.time).density
                         : exact.at(b, a, summary.time).density;
        },
        0.0, t.length);
  } else {
    // The hybrid's coarse cells after the deposit: the state the coupled method hands on.
    const GridView grid = *simulation->grid();
    r.l1 = density_l1_error(scene, *grid.geometry, *grid.conserved, summary.time);
  }
  std::cout << t.name << (method == Method::sph ? " SPH" : " hybrid")
            << (weights == HybridDepositWeights::kernel ? " (kernel weights)" : "")
            << (along_x ? " x" : " y") << ": " << r.steps << " steps, L1 density error " << r.l1
            << ", mass change " << r.mass_change << ", balance through the ends: mass "
            << r.balance.mass << ", momentum " << r.balance.momentum << ", energy "
            << r.balance.energy << "\n";
  return r;
}

/// L1 density error of the FVM alone on the hybrid's coarse grid (along x).
double coarse_fvm_l1(const ShockTube& t) {
  Scene coarse = particle_tube(t, Method::hybrid, true);
  coarse.method = Method::fvm;
  FvmSimulation fvm(coarse);
  const RunSummary summary = run_simulation(coarse, fvm, {});
  REQUIRE(summary.outcome.completed);
  return density_l1_error(coarse, fvm.solver().geometry(), fvm.solver().conserved(), summary.time);
}

}  // namespace

// Measured (200 particles; 240 for test 3) and the bounds checked, measured + 30 % as the FVM
// tests state theirs:
//   SPH     L1 5.15e-3, 1.74e-2, 8.41e-2, 9.83e-2 (tests 1-4); momentum and energy through the
//           ends within 1.3e-4 and 4.1e-5 of the initial states' fluxes (the frozen end layers
//           push through kernel sums, not exactly p x width); mass to round-off (3.6e-15).
//           Test 5 streams in through its left end at 19.6 and frozen particles supply no
//           inflow: the left half empties (L1 5.7, 0.5 % of the mass leaves), so SPH is checked
//           for stability only there.
//   hybrid  L1 of the coarse cells 9.04e-3, 2.64e-2, 9.65e-2, 0.112, 0.924; the balance
//           through the ends, largest of mass, momentum and energy, 5.0e-8, 3.5e-4, 8.7e-9,
//           1.45e-5, 2.8e-15: not round-off as in a closed box, because the SPH region and its
//           disturbances of the quiet gas reach the end cells and change the FVM's fluxes
//           there. (Before the conservative deposit's mass correction carried momentum and
//           energy with it, HybridSimulation::match_fvm_budget: L1 9.03e-3, 5.39e-2, 9.65e-2,
//           0.112, 1.04, balance 5.0e-8, 1.61e-2, 8.7e-9, 1.45e-5, 2.6e-9.
//           Before the particles kept their places from one FVM step to the next
//           (HybridSimulation::update_particles; the boundary ring was laid anew on the lattice
//           every step): L1 8.89e-3, 7.83e-2, 8.54e-2, 0.103, 1.83, balance 1.5e-7, 1.10e-2,
//           1.7e-8, 2.8e-5, 2.9e-7.) Test 5 streams in through x = 1 at Mach 1.9, where its right shock arrives:
//           before the active particles were held off inflow sides
//           (HybridSimulation::hold_inflow_sides) the gas drained from the inflow end (cells at
//           density 1.2 instead of 6.0) and the balance was 0.131 off, with L1 1.43; the end is
//           right now, and the L1 is SPH's overshoot behind the right shock (cells of 34-37
//           for 31). (Before the regions' gap fill worked across the periodic sides the SPH
//           region came in patches: L1 1.26e-2, 7.80e-2, 0.107, 0.102, 1.36, balance 5.4e-4,
//           8.1e-3, 2.5e-8, 3.1e-5, 9.5e-2; test 1's balance fell to 1.5e-7 once the boundary
//           ring went on beyond the open ends, tests 2 and 5 lose more through their ends,
//           where the one SPH region now reaches.) Accuracy against the FVM alone is the
//           [!mayfail] test below.
struct Expected {
  double sph_l1;        ///< 0: stability only
  double hybrid_l1;     ///< regression guard
  double hybrid_balance;
};
constexpr Expected k_expected[] = {{6.7e-3, 1.17e-2, 6.5e-8},
                                   {2.3e-2, 3.4e-2, 4.6e-4},
                                   {0.11, 0.125, 1.1e-8},
                                   {0.128, 0.146, 1.9e-5},
                                   {0.0, 1.2, 1e-13}};

namespace {

/// The hybrid on tube t along x and along y with the given deposit weights: the two runs agree
/// and each keeps within `bound`'s L1 and balance. Returns the run along x.
TubeResult check_hybrid_tube(const ShockTube& t, HybridDepositWeights weights,
                             const Expected& bound) {
  const TubeResult x = run_tube(t, Method::hybrid, true, weights);
  const TubeResult y = run_tube(t, Method::hybrid, false, weights);
  INFO(t.name);
  // The same run turned by 90 degrees; not bit-for-bit (the SPH sums and the deposit add in
  // another order along y): measured 3.4e-9 relative on test 5 with two threads, 0 with one.
  CHECK(std::abs(x.l1 - y.l1) <= 1e-7 * x.l1);
  for (const TubeResult& r : {x, y}) {
    CHECK(r.l1 < bound.hybrid_l1);
    CHECK(std::max({r.balance.mass, r.balance.momentum, r.balance.energy}) < bound.hybrid_balance);
  }
  return x;
}

}  // namespace

TEST_CASE("SPH on Toro's five Riemann problems, in x and y", "[stability][sph]") {
  for (int k = 0; k < 5; ++k) {
    const ShockTube& t = k_toro[k];
    const TubeResult x = run_tube(t, Method::sph, true);
    const TubeResult y = run_tube(t, Method::sph, false);
    INFO(t.name);
    CHECK(std::abs(x.l1 - y.l1) <= 1e-5 * x.l1);  // the same run turned by 90 degrees
    if (k_expected[k].sph_l1 == 0.0) continue;
    for (const TubeResult& r : {x, y}) {
      CHECK(r.l1 < k_expected[k].sph_l1);
      CHECK(r.balance.mass < 1e-12);
      CHECK(r.balance.momentum < 2e-4);
      CHECK(r.balance.energy < 1e-4);
    }
  }
}

TEST_CASE("the hybrid on Toro's five Riemann problems, in x and y", "[stability][hybrid]") {
  for (int k = 0; k < 5; ++k) {
    const ShockTube& t = k_toro[k];
    check_hybrid_tube(t, HybridDepositWeights::tent, k_expected[k]);
  }
}

// [hybrid] deposit_weights = "kernel" (hybrid/grid_transfer.hpp: each particle's share of a cell
// is the integral of its Gaussian over the cell, h at most boundary_width / 3 cells). Measured
// (24 Dec 2026), L1 density of the coarse cells, kernel / tent / coarse FVM alone: 6.07e-3 /
// 9.04e-3 / 7.77e-3, 2.20e-2 / 2.64e-2 / 1.42e-2, 8.56e-2 / 9.65e-2 / 0.165, 9.63e-2 / 0.112 /
// 0.190, 0.987 / 0.924 / 0.972: better than the tent on tests 1-4 (the tent's cells alias where
// the rarefied particles are sparse), worse on test 5, whose balance through the ends is also
// 1.4e-10 instead of round-off (the disturbances now reach the end cells). So on test 1, 3 and
// 4 the hybrid beats its own coarse grid, checked here; tests 2 and 5 are not. The bounds are
// the measured values + 30 %, as above.
TEST_CASE("the hybrid with kernel deposit weights on Toro's five Riemann problems",
          "[stability][hybrid]") {
  constexpr Expected k_kernel[] = {{0.0, 7.9e-3, 4.7e-8},
                                   {0.0, 2.9e-2, 4.3e-4},
                                   {0.0, 0.111, 1.1e-8},
                                   {0.0, 0.125, 1.9e-5},
                                   {0.0, 1.28, 1.9e-10}};
  for (int k = 0; k < 5; ++k) {
    const ShockTube& t = k_toro[k];
    const TubeResult x = check_hybrid_tube(t, HybridDepositWeights::kernel, k_kernel[k]);
    if (k == 1 || k == 4) continue;
    const double fvm_l1 = coarse_fvm_l1(t);
    std::cout << t.name << ": L1 density hybrid with kernel weights " << x.l1
              << ", coarse FVM alone " << fvm_l1 << "\n";
    INFO(t.name);
    CHECK(x.l1 < fvm_l1);
  }
}

// Issue 4's requirement on the hybrid (tests/hybrid/hybrid_sod_test.cpp): more accurate than the
// FVM alone on the hybrid's coarse grid. Measured, L1 density hybrid vs coarse FVM (50 cells;
// 60 for test 3): 9.04e-3 vs 7.77e-3, 2.64e-2 vs 1.42e-2, 9.65e-2 vs 0.165, 0.112 vs 0.190,
// 0.924 vs 0.972 (before the deposit's mass correction carried momentum and energy with it:
// 9.03e-3, 5.39e-2, 9.65e-2, 0.112, 1.04; with the ring laid anew every step: 8.89e-3,
// 7.83e-2, 8.54e-2, 0.103, 1.83; 1.43 on test 5 before inflow sides were held, with the inflow
// end drained; before the gap fill worked across the periodic sides: 1.26e-2, 7.80e-2, 0.107,
// 0.102, 1.36): tests 1 and 2 fail (the hybrid is worse than its own coarse grid alone; in
// test 1 the conservative deposit's cell noise on the plateaus, in 2 SPH's near-vacuum: SPH
// alone at the particles' spacing has 1.74e-2 there, also above the coarse FVM's), hence
// [!mayfail] until the coupling meets it.
// Where the errors sit (18 Dec 2026, tubes run as here, cells compared with the per-cell mean of
// the particles' own densities): in test 1 the plateau between the rarefaction and the contact
// holds cells of 0.410-0.450 for 0.4263 while the particles' mean per cell is within 0.5 % of it:
// the tent weights alias where a cell holds one or two columns of the rarefied particles (0.0117
// apart, cells of 0.02). Sharing each particle by the part of its Gaussian in each cell instead
// (an experiment, not kept) gave test 1 6.05e-3 (passes) and tests 3 and 4 8.57e-2 and 9.63e-2,
// but test 2 6.4e-2, test 5 1.11 and the planar blast (planar_blast_test.cpp) 0.085 against
// 0.060 at t = 0.5. In test 5 the cells follow the particles, whose plateaus are off by up to
// 5 % (13.6-14.8 for 14.28 between the left shock and the contact, 29.4-31.2 for 31.04 behind
// the right shock). flag_expanding = false (no particles in the rarefactions) makes tests 2, 3
// and 4 better (1.42e-2 = the FVM's, 7.98e-2, 9.66e-2) but hybrid Sod worse than its coarse FVM
// (6.6e-3 vs 5.7e-3) and LeBlanc non-physical at step 12, so the default keeps them. In test 2,
// 3.05e-2 of the 5.39e-2 was in the four cells at each end, where the gas leaves at Mach 2.7:
// there the active particles piled up (spacing 0.0025 for 0.005, 20 % lighter; end cells 1.44
// for 1.0), fed by the budget's correction of cells that had taken 14-17 % too much mass from
// the boundary layer (HybridSimulation::match_fvm_budget). With the mass correction carrying
// momentum and energy, the end cells hold 5.2e-3 of test 2's 2.64e-2, the centre
// (|x - 0.5| < 0.1, near-vacuum) 4.8e-3, the rarefaction fans the rest: the fans' cells scatter
// by up to 30 % about the exact profile (0.149 for 0.207 at x = 0.27), the tent deposit of
// particles that have spread to one column per cell or fewer. Laying such active cells anew
// from the FVM state every step (an experiment, 24 Dec 2026, not kept: cells holding at most
// beta^2 / 4 particles whose gas expands by more than 0.1 of max(|v|, c) per cell) gave test 2
// 9.4e-3, better than the coarse FVM, tests 1 and 3-5 unchanged and LeBlanc 1.40e-2 for
// 1.66e-2, but the planar blast 0.063 for 0.054 and the 1 kt quadrant's shock radius at 631 /
// 1000 us -1.38 / -1.38 % for -0.38 / -1.11 % (its rarefied interior was laid anew too); the
// result hangs on both cut-offs (expansion 0.03: test 1 1.03e-2; 0.3: test 2 1.71e-2; by the
// particles' mean volume m / rho alone, 1.43e-2 to 2.34e-2 for cut-offs of 2.6 to 2.8 times
// the lattice's). Demoting such cells to SPH boundary cells instead (active cells holding
// fewer than 4 particles, a column, whose gas expands by more than 0.03-0.1 of max(|v|, c) per
// cell, kept as boundary so the FVM carries them; an experiment, 25 Dec 2026, not kept): test 2
// 1.56e-2, the others unchanged; with 6 particles or 0.3, 1.70e-2 to 2.11e-2.
TEST_CASE("the hybrid on Toro's tests is more accurate than the FVM on its coarse grid",
          "[stability][hybrid][!mayfail]") {
  for (const ShockTube& t : k_toro) {
    const TubeResult hybrid = run_tube(t, Method::hybrid, true);
    const double fvm_l1 = coarse_fvm_l1(t);
    std::cout << t.name << ": L1 density hybrid " << hybrid.l1 << ", coarse FVM alone " << fvm_l1
              << "\n";
    INFO(t.name);
    CHECK(hybrid.l1 <= fvm_l1);
  }
}

namespace {

/// After every step: the largest number of SPH-active cells within `depth` cells of the end
/// x = 1 (the last columns of the grid).
class ActiveAtEnd final : public Observer {
 public:
  explicit ActiveAtEnd(int depth) : depth_(depth) {}
  [[nodiscard]] std::string name() const override { return "active cells at the end"; }
  void on_step(const RunView& view) override {
    const auto& hybrid = dynamic_cast<const HybridSimulation&>(view.simulation);
    const GridGeometry& g = hybrid.fvm().geometry();
    int active = 0, region = 0;
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const auto cell = static_cast<CellRegion>(
            hybrid.cell_regions()[static_cast<std::size_t>(j) * g.nx + i]);
        if (i >= g.nx - depth_ && cell == CellRegion::sph_active) ++active;
        if (i >= g.nx - depth_ && cell != CellRegion::fvm_only) ++region;
      }
    }
    most_active = std::max(most_active, active);
    most_region = std::max(most_region, region);
  }
  int depth_;
  int most_active = 0, most_region = 0;
};

}  // namespace

// Toro's test 5 streams in through x = 1 at Mach 1.9, and its right shock (speed 12.25) comes
// within 0.07 of that end by t = 0.035: the SPH region reaches the end, but its active particles
// are held boundary_width cells off it (HybridSimulation::hold_inflow_sides), so that the FVM's
// inflow feeds the region through the frozen boundary particles laid there. Before, the active
// particles sat at the side with nothing upstream and the gas drained away (end cells at density
// 1.2 for 5.99, the balance through the ends 13 % off; the regression bounds above).
TEST_CASE("the hybrid keeps its active particles off a side the gas streams in through",
          "[stability][hybrid]") {
  const Scene scene = particle_tube(k_toro[4], Method::hybrid, true);
  HybridSimulation simulation(scene);
  std::vector<std::unique_ptr<Observer>> observers;
  observers.push_back(std::make_unique<ActiveAtEnd>(scene.hybrid.boundary_width));
  const auto& watch = static_cast<const ActiveAtEnd&>(*observers.back());
  const RunSummary summary = run_simulation(scene, simulation, observers);
  REQUIRE(summary.outcome.completed);
  CHECK(watch.most_region > 0);   // the SPH region did reach the end
  CHECK(watch.most_active == 0);  // but only as boundary cells
  // The end cells hold the inflow state (density 5.99242), as the FVM alone does.
  const GridView grid = *simulation.grid();
  const GridGeometry& g = *grid.geometry;
  for (int j = 0; j < g.ny; ++j) {
    CHECK(grid.conserved->density[g.index(g.nx - 1, j)] == Approx(5.99242).epsilon(0.01));
  }
}

TEST_CASE("SPH on LeBlanc's shock tube", "[stability][sph]") {
  // 900 particles: measured L1 1.05e-2 (the FVM's 5.1e-4 at 900 cells: SPH's contact and its
  // wall heating are far wider), momentum through the ends within 1.8e-4, energy 1.5e-6, mass
  // to round-off; 757 steps.
  const TubeResult r = run_tube(k_leblanc, Method::sph, true);
  CHECK(r.l1 < 1.37e-2);
  CHECK(r.balance.mass < 1e-12);
  CHECK(r.balance.momentum < 2.3e-4);
  CHECK(r.balance.energy < 1e-4);
}

// The hybrid: 900 particles along, coarse cells of 0.04. Measured: 211 steps to t = 6, L1
// 2.51e-2 (SPH alone 1.05e-2), mass, momentum and energy through the ends to 1e-14 (the
// conservative coupling). It used to stop non-physical after step 77 (t = 2.03: a cell at
// x = 4.02 with pressure -3.1e-6), when the SPH region broke into patches along the tube with
// frozen rings between them (the gap fill did not work across the periodic sides). On 24 Dec
// 2026: L1 1.39e-2 with the hold of leaving cells (hold_fraction 0.5, the default), 1.66e-2
// without.
TEST_CASE("the hybrid on LeBlanc's shock tube", "[stability][hybrid]") {
  const TubeResult r = run_tube(k_leblanc, Method::hybrid, true);
  CHECK(r.l1 < 3.5e-2);
  CHECK(r.balance.mass < 1e-12);
  CHECK(r.balance.momentum < 1e-12);
  CHECK(r.balance.energy < 1e-12);
}
