// Hard 2D cases for SPH and the hybrid (issue 8), as fvm_2d_test.cpp runs them for the FVM: a
// point blast with its energy in one particle (SPH) or one cell (hybrid), Liska-Wendroff's
// implosion in a closed box (both) and configuration 3 (hybrid; SPH's frozen boundary layers
// cannot supply the inflow through its open sides), a shock leaving through an outflow end,
// and hybrid particle regions that appear with a shock and disappear when it has left. The FVM
// cases are in fvm_2d_test.cpp, the charges in charges_test.cpp.
// Noh's implosion in particles is tests/sph/noh_test.cpp (label stability).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

#include "hybrid/hybrid_simulation.hpp"
#include "methods/simulation_factory.hpp"
#include "reference/sedov_taylor.hpp"
#include "run/observer.hpp"
#include "run/probes.hpp"
#include "run/run_loop.hpp"
#include "sph/particle_probes.hpp"
#include "sph/sph_simulation.hpp"
#include "stability_checks.hpp"

using namespace blast;
using namespace blast::stability;

namespace {

Region box_region(std::array<double, 4> box, GasState state) {
  Region r;
  r.shape = RegionShape::box;
  r.box = box;
  r.state = state;
  return r;
}

const char* method_name(const Scene& scene) {
  return scene.method == Method::sph ? "SPH" : "hybrid";
}

/// Largest |rho(x, y) - rho(y, x)| / rho over the particles, each against the particle nearest
/// its mirror image (brute force), and the largest mirror distance / spacing: SPH sums its
/// neighbours in cell-list order, which the mirror does not share, so not to round-off.
std::pair<double, double> particle_diagonal_asymmetry(const ParticleView& p, double spacing) {
  double worst_density = 0.0, worst_distance = 0.0;
  for (std::size_t n = 0; n < p.count; ++n) {
    double best = 1e300;
    std::size_t mirror = n;
    for (std::size_t m = 0; m < p.count; ++m) {
      const double dx = p.position_x[m] - p.position_y[n], dy = p.position_y[m] - p.position_x[n];
      const double d2 = dx * dx + dy * dy;
      if (d2 < best) best = d2, mirror = m;
    }
    worst_distance = std::max(worst_distance, std::sqrt(best) / spacing);
    worst_density =
        std::max(worst_density, std::abs(p.density[n] - p.density[mirror]) / p.density[n]);
  }
  return {worst_density, worst_distance};
}

/// max |rho(i, j) - rho(j, i)| / rho over the grid.
double grid_diagonal_asymmetry(const GridView& grid) {
  const GridGeometry& g = *grid.geometry;
  const CellField& rho = grid.conserved->density;
  double worst = 0.0;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      worst = std::max(worst,
                       std::abs(rho[g.index(i, j)] - rho[g.index(j, i)]) / rho[g.index(i, j)]);
  return worst;
}

Scene single_cell_sedov(Method method) {
  // E = 1 per unit length in the middle particle (SPH: 65 x 65 particles) or the middle coarse
  // cell (hybrid: 33 x 33 cells of 4 x 4 particles) of the unit square; ambient rho = 1,
  // p = 1e-5; t = 0.05, Sedov-Taylor radius 0.23, far from the reflecting walls.
  Scene s;
  s.name = "sedov-one-cell";
  s.method = method;
  const int n = method == Method::sph ? 65 : 33;
  s.domain.cell_size = 1.0 / n;
  s.domain.boundary = {BoundaryKind::reflect, BoundaryKind::reflect, BoundaryKind::reflect,
                       BoundaryKind::reflect};
  s.hybrid.beta = 4;
  s.ambient = {1.0, 0.0, 0.0, 1e-5};
  const double c = (n / 2) / static_cast<double>(n);
  Region cell = box_region({c, c + 1.0 / n, c, c + 1.0 / n}, {1.0, 0.0, 0.0, 1.0});
  cell.state.pressure = (1.4 - 1.0) * n * n;  // E = p / (gamma - 1) dx^2 = 1
  s.regions.push_back(cell);
  s.time.end_time = 0.05;
  return s;
}

}  // namespace

TEST_CASE("a point blast with its energy in one particle or one cell stays physical",
          "[stability][sph][hybrid]") {
  for (Method method : {Method::sph, Method::hybrid}) {
    const Scene scene = single_cell_sedov(method);
    auto simulation = make_simulation(scene);
    const Totals before = simulation->totals();
    const RunSummary summary = run_simulation(scene, *simulation, {});
    INFO(method_name(scene) << ": " << summary.outcome.failure);
    REQUIRE(summary.outcome.completed);
    require_physical(*simulation);
    const Totals after = simulation->totals();
    const RadialProfile profile =
        method == Method::sph
            ? sph::radial_density_profile(*simulation->particles(), {0.5, 0.5}, 1.0 / 65)
            : radial_density_profile(*simulation->grid()->geometry, *simulation->grid()->conserved,
                                     {0.5, 0.5}, 1.0 / 33);
    const double radius = shock_radius(profile, 1.0);
    const double exact = sedov_taylor_radius(1.0, 1.0, 0.05, 1.4);
    const double energy_change = std::abs(after.energy / before.energy - 1.0);
    const double mass_change = std::abs(after.mass / before.mass - 1.0);
    std::cout << method_name(scene) << " single-cell Sedov: " << summary.steps
              << " steps, radius " << radius << " (Sedov-Taylor " << exact << "), energy change "
              << energy_change << ", mass change " << mass_change << "\n";
    // Measured: SPH 0.2196 (2.2 % inside), hybrid 0.2248 (0.1 %), against 0.2245; energy and
    // mass to round-off (1.3e-13 and 0; 2.4e-15 and 4.4e-16). The FVM test's bounds.
    CHECK(std::abs(radius - exact) / exact < 0.05);
    CHECK(energy_change < 1e-12);  // a closed box
    CHECK(mass_change < 1e-12);
  }
}

TEST_CASE("Liska-Wendroff implosion in a closed box, SPH and hybrid", "[stability][sph][hybrid]") {
  for (Method method : {Method::sph, Method::hybrid}) {
    Scene s;
    s.name = "implosion";
    s.method = method;
    s.domain.x_max = s.domain.y_max = 0.3;
    // SPH: 50 x 50 particles; hybrid: 25 x 25 coarse cells, particles of 0.3 / 50 as SPH's
    // (beta 2; at beta 4 the hybrid part took 4 minutes of the suite).
    s.domain.cell_size = method == Method::sph ? 0.3 / 50 : 0.3 / 25;
    s.hybrid.beta = 2;
    s.domain.boundary = {BoundaryKind::reflect, BoundaryKind::reflect, BoundaryKind::reflect,
                         BoundaryKind::reflect};
    s.ambient = {1.0, 0.0, 0.0, 1.0};
    Region corner;
    corner.shape = RegionShape::half_plane;  // x + y < 0.15
    corner.point = {0.075, 0.075};
    corner.normal = {-std::sqrt(0.5), -std::sqrt(0.5)};
    corner.state = {0.125, 0.0, 0.0, 0.14};
    s.regions.push_back(corner);
    s.time.end_time = 0.6;
    auto simulation = make_simulation(s);
    const Totals before = simulation->totals();
    const RunSummary summary = run_simulation(s, *simulation, {});
    INFO(method_name(s) << ": " << summary.outcome.failure);
    REQUIRE(summary.outcome.completed);
    require_physical(*simulation);
    const Totals after = simulation->totals();
    const double energy_change = std::abs(after.energy / before.energy - 1.0);
    const double mass_change = std::abs(after.mass / before.mass - 1.0);
    std::cout << method_name(s) << " implosion: " << summary.steps << " steps, energy change "
              << energy_change << ", mass change " << mass_change;
    // Measured with two threads: SPH 450 steps, density 2.5e-15 and position 1.4e-13 spacings
    // off the mirror; hybrid (beta 2) 115 steps, cells 3.1e-14 off; totals to 5.3e-14.
    if (method == Method::sph) {
      const auto [density, distance] =
          particle_diagonal_asymmetry(*simulation->particles(), s.domain.cell_size);
      std::cout << ", diagonal asymmetry: density " << density << ", position " << distance
                << " spacings\n";
      CHECK(density < 1e-11);
      CHECK(distance < 1e-10);
    } else {
      const double asymmetry = grid_diagonal_asymmetry(*simulation->grid());
      std::cout << ", diagonal asymmetry of the cells " << asymmetry << "\n";
      CHECK(asymmetry < 1e-10);
    }
    CHECK(energy_change < 1e-12);
    CHECK(mass_change < 1e-12);
  }
}

TEST_CASE("Liska-Wendroff configuration 3 with the hybrid", "[stability][hybrid]") {
  // 50 x 50 coarse cells, particles of 1/100 (beta 2) where flagged; as the FVM test, t = 0.4.
  // Measured: 61 steps, 9,816 particles at most, physical throughout; the cells' diagonal
  // asymmetry is 2.5 % of the density with two OpenMP threads, 8.0 % with one (the FVM alone:
  // 0), printed, not checked: the particle lattice and the SPH sums are not mirror-symmetric.
  // On 24 Dec 2026: 18,841 particles at most, asymmetry 1.8e-3 with the hold of leaving cells
  // (hold_fraction 0.5, the default), 4.2e-3 without.
  Scene s;
  s.name = "riemann2d-3";
  s.method = Method::hybrid;
  s.domain.cell_size = 1.0 / 50;
  s.hybrid.beta = 2;
  s.ambient = {0.138, 1.206, 1.206, 0.029};  // lower left
  s.regions.push_back(box_region({0.8, 1.0, 0.8, 1.0}, {1.5, 0.0, 0.0, 1.5}));
  s.regions.push_back(box_region({0.0, 0.8, 0.8, 1.0}, {0.5323, 1.206, 0.0, 0.3}));
  s.regions.push_back(box_region({0.8, 1.0, 0.0, 0.8}, {0.5323, 0.0, 1.206, 0.3}));
  s.time.end_time = 0.4;
  HybridSimulation simulation(s);
  const RunSummary summary = run_simulation(s, simulation, {});
  INFO(summary.outcome.failure);
  REQUIRE(summary.outcome.completed);
  require_physical(simulation);
  std::cout << "hybrid configuration 3: " << summary.steps << " steps, "
            << simulation.hybrid_counters().peak_particles
            << " particles at most, diagonal asymmetry of the cells "
            << grid_diagonal_asymmetry(*simulation.grid()) << "\n";
}

namespace {

/// Counts the particles beyond x = `x_watch` after every step.
class ParticleWatch final : public Observer {
 public:
  explicit ParticleWatch(double x_watch) : x_watch_(x_watch) {}
  [[nodiscard]] std::string name() const override { return "particle watch"; }
  void on_step(const RunView& view) override {
    const auto p = view.simulation.particles();
    std::size_t beyond = 0;
    if (p) {
      for (std::size_t n = 0; n < p->count; ++n) beyond += p->position_x[n] > x_watch_;
      most_ = std::max(most_, p->count);
    }
    peak_beyond_ = std::max(peak_beyond_, beyond);
    last_beyond_ = beyond;
  }
  double x_watch_;
  std::size_t most_ = 0, peak_beyond_ = 0, last_beyond_ = 0;
};

/// Counts, from the cell regions after every step, the cells that enter the SPH region within
/// kQuickReentrySteps FVM steps of leaving it: the hybrid's own counter
/// (HybridCounters::quick_reentries) computed independently.
class RegionFlicker final : public Observer {
 public:
  [[nodiscard]] std::string name() const override { return "region flicker"; }
  void on_start(const RunView& view) override {
    previous_ = *view.simulation.grid()->region;
    left_at_.assign(previous_.size(), -1);
  }
  void on_step(const RunView& view) override {
    const std::vector<std::int8_t>& now = *view.simulation.grid()->region;
    const long step = view.step - 1;  // the step just taken, counted from 0
    const auto fvm = static_cast<std::int8_t>(CellRegion::fvm_only);
    for (std::size_t c = 0; c < now.size(); ++c) {
      if (previous_[c] != fvm && now[c] == fvm) left_at_[c] = step;
      if (previous_[c] == fvm && now[c] != fvm && left_at_[c] >= 0 &&
          step - left_at_[c] <= kQuickReentrySteps) {
        ++reentries_;
      }
    }
    previous_ = now;
  }
  std::vector<std::int8_t> previous_;
  std::vector<long> left_at_;
  long reentries_ = 0;
};

/// Sod's tube on [0, 1] with the interface at 0.3, to t = 0.5: the shock (speed 1.7522) leaves
/// x = 1 at t = 0.40; the contact (speed 0.92745) is at 0.764 at the end, so x > 0.9 holds the
/// uniform post-shock state rho = 0.26557, p = 0.30313, u = 0.92745 (Toro 4.3.3). A reflection
/// off the outflow end would disturb it. 200 particles along the tube.
Scene sod_leaving(Method method) {
  Scene s;
  s.name = "sod-out";
  s.method = method;
  const double spacing = 1.0 / 200;
  s.hybrid.beta = 4;
  s.domain.cell_size = method == Method::hybrid ? 4 * spacing : spacing;
  s.domain.y_max = method == Method::hybrid ? 4 * s.domain.cell_size : spacing;
  s.domain.boundary = {BoundaryKind::outflow, BoundaryKind::outflow, BoundaryKind::periodic,
                       BoundaryKind::periodic};
  s.ambient = {1.0, 0.0, 0.0, 1.0};
  Region right;
  right.shape = RegionShape::half_plane;
  right.point = {0.3, 0.0};
  right.normal = {1.0, 0.0};
  right.state = {0.125, 0.0, 0.0, 0.1};
  s.regions.push_back(right);
  s.time.end_time = 0.5;
  return s;
}

struct PostShock {
  double density = 0.0, pressure = 0.0, velocity = 0.0;  ///< largest relative deviations
};

void note(PostShock& worst, double rho, double p, double u) {
  worst.density = std::max(worst.density, std::abs(rho / 0.26557 - 1.0));
  worst.pressure = std::max(worst.pressure, std::abs(p / 0.30313 - 1.0));
  worst.velocity = std::max(worst.velocity, std::abs(u / 0.92745 - 1.0));
}

/// What a hybrid run of sod_leaving() leaves at the outflow end.
struct HybridOutlet {
  PostShock worst;                                         ///< in x > 0.9 at the end
  std::size_t peak_beyond = 0, last_beyond = 0, most = 0;  ///< particles beyond x = 0.9; in all
  long reentries = 0;       ///< the hybrid's counter (HybridCounters::quick_reentries)
  long reentries_seen = 0;  ///< the same, counted from the cell regions (RegionFlicker)
};

/// Sod out through x = 1 with the hybrid, [hybrid] hold_fraction as given.
HybridOutlet run_hybrid_outlet(double hold_fraction) {
  Scene s = sod_leaving(Method::hybrid);
  s.hybrid.hold_fraction = hold_fraction;
  HybridSimulation simulation(s);
  std::vector<std::unique_ptr<Observer>> observers;
  observers.push_back(std::make_unique<ParticleWatch>(0.9));
  const auto& watch = static_cast<const ParticleWatch&>(*observers.back());
  observers.push_back(std::make_unique<RegionFlicker>());
  const auto& flicker = static_cast<const RegionFlicker&>(*observers.back());
  const RunSummary summary = run_simulation(s, simulation, observers);
  INFO(summary.outcome.failure);
  REQUIRE(summary.outcome.completed);
  require_physical(simulation);
  HybridOutlet r;
  const GridView grid = *simulation.grid();
  const GridGeometry& g = *grid.geometry;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      if (g.x_center(i) < 0.9) continue;
      const std::size_t k = g.index(i, j);
      const auto& u = *grid.conserved;
      const Primitive q = simulation.gas().to_primitive(
          {u.density[k], u.momentum_x[k], u.momentum_y[k], u.energy[k]});
      note(r.worst, q.density, q.pressure, q.velocity_x);
    }
  }
  r.peak_beyond = watch.peak_beyond_, r.last_beyond = watch.last_beyond_, r.most = watch.most_;
  r.reentries = simulation.hybrid_counters().quick_reentries;
  r.reentries_seen = flicker.reentries_;
  std::cout << "hybrid Sod (hold_fraction " << hold_fraction
            << "), shock out through x = 1: post-shock state in x > 0.9 within " << r.worst.density
            << " (density), " << r.worst.pressure << " (pressure), " << r.worst.velocity
            << " (velocity); particles beyond x = 0.9: " << r.peak_beyond << " at most, "
            << r.last_beyond << " at the end (of " << r.most
            << " at most in all); cells laid anew within " << kQuickReentrySteps
            << " steps of leaving the SPH region: " << r.reentries << "\n";
  return r;
}

/// The run of the default coupling, shared by the tests below (run once).
const HybridOutlet& hybrid_outlet() {
  static const HybridOutlet result = run_hybrid_outlet(HybridParams{}.hold_fraction);
  return result;
}

/// The same without the hold of leaving cells (hold_fraction 0, as the blast scenes run).
const HybridOutlet& unheld_outlet() {
  static const HybridOutlet result = run_hybrid_outlet(0.0);
  return result;
}

}  // namespace

// The particle region comes with the shock (800 particles beyond x = 0.9 at most) and goes with
// it (none at the end). Before the boundary ring went on beyond open sides
// (HybridSimulation::lay_outflow_ring) the particles at the end had half a kernel of
// neighbours and 592 of them stayed. The hybrid's count of quick re-entries into the SPH region
// is checked against one made from the cell regions after every step (measured: 36).
TEST_CASE("hybrid: a shock's particle region leaves with it through an outflow end",
          "[stability][hybrid]") {
  const HybridOutlet& r = hybrid_outlet();
  CHECK(r.peak_beyond > 0);
  CHECK(r.last_beyond == 0);
  CHECK(r.reentries == r.reentries_seen);
}

// Measured at t = 0.5 (200 particles along, coarse cells of 0.02), in x > 0.9: density 0.85 %,
// pressure 1.14 % and velocity 1.90 % off the post-shock state (24 Dec 2026). This test was
// written failing and was [!mayfail] until the hold of leaving cells (hold_fraction,
// HybridSimulation::hold_leaving_cells) became the default: without it 3.9 / 5.5 / 5.2 % (4.2,
// 2.9 and 2.9 % before the conservative deposit's mass correction carried the energy of the
// gas it moves, HybridSimulation::match_fvm_budget, which moves the contact's pressure; with
// the boundary ring laid anew every step, before the particles kept their places, 2.7, 4.0 and
// 3.9 %; 2.5, 3.4 and 4.5 % before the inflow end x = 0, where the rarefaction left, was held
// off the active particles, HybridSimulation::hold_inflow_sides; 38 %, 50 % and 71 % before the
// boundary ring went on beyond open sides).
// The disturbances are not made at the end: they start where cells leave the SPH region and
// enter it again a step or two later (the flags of the deposited cells, at the threshold of
// 0.05, flicker there), each time laid anew on the lattice next to particles that stayed, whose
// spacing the flow has changed. Traced 24 Dec 2026 (cells of 0.02, their particles counted
// each step, without the hold): behind the contact, cells at x = 0.43-0.47 left at t = 0.268,
// came back at 0.275, left at 0.283 and came back at 0.297 with 4 columns of particles against
// the 1-2 of the rarefied gas around them, and at t = 0.3 the particles there moved at
// 1.18-1.56 and 0.52 for 0.927; ahead of the contact, cells at x = 0.81-0.85 left at t = 0.384
// and came back at 0.392 with 4 columns against the 8-9 of the shocked gas, and the particles
// there moved at 0.55-1.27. These waves run out through x > 0.9. Measured and not kept (x > 0.9
// at t = 0.5, density / pressure / velocity): a hysteresis that flags active cells down to 0.8
// of the threshold, 0.7 / 1.0 / 4.3 % (0.7: the region stays at the end, 24 / 33 / 43 %), but
// Toro 5 1.03 and configuration 3's diagonal asymmetry 6x; cells kept as boundary cells for 8
// steps after they stop being active, 0.55 / 0.73 / 1.27 % (4 steps: 1.6 / 2.2 / 3.0 %, 12: 0.9
// / 1.1 / 1.9 %), LeBlanc 0.0092 for 0.0142, but the planar blast 0.063 for 0.053 and the 1 kt
// quadrant 22 % slower, its shock radius at 631 us -1.06 % for -0.38 %; the particles of cells
// that leave kept for 2-8 steps and laid again where the cell comes back, u 4.6 % off and the
// tube's L1 0.022-0.027 for 0.016; thresholds of 0.1, 0.9 / 1.5 / 3.7 %, but hybrid Sod at
// t = 0.15 6.0e-3 for 3.3e-3 (its contact left to the FVM); the flags of active cells taken
// from a 1-2-1 smoothing of their values, the tube's L1 0.020 for 0.016; the flags of active
// cells from the mean of their particles' own gradients (and div v), 23 / 32 / 41 % (the region
// stays at the end, where the particles' gradients feel the side); cells that enter the region
// among active particles laid at those particles' spacing instead of the lattice's (n x n
// sites, n = beta (m_lattice / m_neighbours)^1/2), 1.5 / 1.0 / 2.9 %, but 16 particles stayed
// at the end (waves of 5-8 % in u remain inside); the same for entering boundary cells too,
// 0.4 / 0.8 / 5.1 %, and the planar blast 0.112.
TEST_CASE("hybrid: after a shock has left through an outflow end, the post-shock state is there",
          "[stability][hybrid]") {
  const HybridOutlet& r = hybrid_outlet();
  CHECK(r.worst.density < 0.02);
  CHECK(r.worst.pressure < 0.02);
  CHECK(r.worst.velocity < 0.02);
}

// Without the hold (hold_fraction 0, the blast scenes' setting): the region still leaves with
// the shock (784 particles beyond x = 0.9 at most, none at the end), but the flickering cells
// of the test above are laid anew each time they come back: 176 quick re-entries against the
// default's 36, and the post-shock state in x > 0.9 3.9 / 5.5 / 5.2 % off (not asserted here;
// the blast scenes go without the hold for their shock radius, hold_leaving_cells' comment).
TEST_CASE(
    "hybrid without the hold of leaving cells: a shock's region leaves through an outflow end, "
    "with more cells laid anew",
    "[stability][hybrid]") {
  const HybridOutlet& r = unheld_outlet();
  CHECK(r.peak_beyond > 0);
  CHECK(r.last_beyond == 0);
  CHECK(r.reentries == r.reentries_seen);
  CHECK(2 * hybrid_outlet().reentries < r.reentries);
}

// Measured at t = 0.5 (0.1 after the shock reached x = 1), in 0.9 < x < 1, with the
// zero-gradient open side (sph/outflow_buffer.hpp, the default): density 0.37 %, pressure
// 0.47 % and velocity 0.76 % off the post-shock state. Before the pairs with moving buffer
// particles took the gas particle's own state as their star state (gsph_forces.cpp,
// zero_gradient_at_buffers), the buffer's bin-averaged state, behind the shock as it left,
// pulled on the particles at the side: 3.8 %, 5.3 % and 5.1 % (a reflected rarefaction, then a
// plateau of about rho = 0.256). With the paper's frozen particles (outflow = "frozen"), which
// the shock hits as a wall: 26.8 %, 33.0 % and 10.4 %.
TEST_CASE("SPH: a shock leaves through an outflow end", "[stability][sph]") {
  const Scene s = sod_leaving(Method::sph);
  SphSimulation simulation(s);
  const RunSummary summary = run_simulation(s, simulation, {});
  INFO(summary.outcome.failure);
  REQUIRE(summary.outcome.completed);
  require_physical(simulation);
  PostShock worst;
  const ParticleView p = *simulation.particles();
  const auto active = static_cast<std::int8_t>(ParticleRegion::active);
  for (std::size_t n = 0; n < p.count; ++n) {
    if (p.position_x[n] < 0.9 || p.position_x[n] > 1.0 || p.region[n] != active) continue;
    note(worst, p.density[n], p.pressure[n], p.velocity_x[n]);
  }
  std::cout << "SPH Sod, shock out through x = 1: post-shock state in 0.9 < x < 1 within "
            << worst.density << " (density), " << worst.pressure << " (pressure), "
            << worst.velocity << " (velocity)\n";
  CHECK(worst.density < 0.02);
  CHECK(worst.pressure < 0.02);
  CHECK(worst.velocity < 0.02);
}
