// The hybrid on the cylindrical Sedov blast: shock radius against Sedov-Taylor, conservation in
// a closed box, the coupling's invariants after every step, and the particle count against the
// shock's perimeter.
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>
#include <set>

#include "hybrid/hybrid_probes.hpp"
#include "hybrid/injection_map.hpp"
#include "hybrid_test_util.hpp"
#include "reference/sedov_taylor.hpp"
#include "run/probes.hpp"
#include "scene/scene_parser.hpp"
#include "sph/particle_probes.hpp"

using namespace blast;

namespace {

constexpr auto kBoundary = static_cast<std::int8_t>(ParticleRegion::boundary);

double relative_change(double now, double start) {
  return std::abs(now - start) / std::max(std::abs(start), 1e-300);
}

}  // namespace

// Issue 4's requirement. Measured 2.4 % inside (SPH alone at the same spacing: 2.5 %; 2.6 %
// while the boundary ring was laid anew every step); it was 3.3 % while the conservative
// deposit skipped the cells the blast centre's few particles cover (see
// HybridSimulation::deposit).
TEST_CASE("hybrid Sedov: shock radius within 3% of Sedov-Taylor", "[hybrid][sedov]") {
  const Scene s = testing::hybrid_sedov_quarter();
  HybridSimulation simulation(s);
  const RunSummary summary = testing::run_to_end(s, simulation);
  REQUIRE(summary.outcome.completed);
  const double exact = sedov_taylor_radius(1.0, 1.0, 0.1, 1.4);
  const double from_particles = shock_radius(
      sph::radial_density_profile(*simulation.particles(), {0.0, 0.0}, 1.0 / 128.0), 1.0);
  const GridView grid = *simulation.grid();
  const double from_grid =
      shock_radius(radial_density_profile(*grid.geometry, *grid.conserved, {0.0, 0.0}, 1.0 / 32.0),
                   1.0);
  std::cout << "hybrid Sedov: shock radius " << from_particles << " (particles), " << from_grid
            << " (coarse grid), Sedov-Taylor " << exact << "; "
            << simulation.hybrid_counters().peak_particles << " particles at most, "
            << summary.steps << " FVM steps, " << simulation.hybrid_counters().sub_steps
            << " SPH steps\n";
  CHECK(std::abs(from_particles - exact) / exact < 0.03);
  // The coarse grid holds the deposited SPH state: its peak lies within a coarse cell of it.
  CHECK(std::abs(from_grid - from_particles) < 1.0 / 32.0);
}

TEST_CASE("hybrid conservative deposit conserves to round-off in a closed box",
          "[hybrid][conservation]") {
  for (const HybridDeposit deposit :
       {HybridDeposit::conservative, HybridDeposit::primitive_average}) {
    // The whole blast in a closed box (no wall pushes on it as a whole: the momentum stays 0).
    Scene s = testing::hybrid_sedov_quarter(/*closed=*/true);
    s.domain.x_min = s.domain.y_min = -0.5;
    s.regions.front().energy = 1.0;
    s.hybrid.deposit = deposit;
    s.time.end_time = 0.03;
    HybridSimulation simulation(s);
    const Totals start = simulation.totals();
    const RunSummary summary = testing::run_to_end(s, simulation);
    REQUIRE(summary.outcome.completed);
    const Totals end = simulation.totals();
    const double mass = relative_change(end.mass, start.mass);
    const double energy = relative_change(end.energy, start.energy);
    // The momenta start at zero: relative to the momentum scale sqrt(2 M E).
    const double scale = std::sqrt(2.0 * start.mass * start.energy);
    const double momentum = std::max(std::abs(end.momentum_x - start.momentum_x),
                                     std::abs(end.momentum_y - start.momentum_y)) /
                            scale;
    std::cout << "hybrid closed box, " << hybrid_deposit_name(deposit) << " deposit, "
              << summary.steps << " steps: relative change of mass " << mass << ", momentum "
              << momentum << ", energy " << energy << "\n";
    if (deposit == HybridDeposit::conservative) {
      CHECK(mass <= 1e-12);
      CHECK(momentum <= 1e-12);
      CHECK(energy <= 1e-12);
    }
  }
}

TEST_CASE("hybrid invariants after every step, and the particle count follows the perimeter",
          "[hybrid][regions]") {
  // The paper's own code's blast (scenes/seed-blast.toml: its absolute thresholds and widths).
  const Scene s = load_scene(std::string(BLAST_SOURCE_DIR) + "/scenes/seed-blast.toml");
  HybridSimulation simulation(s);
  const double spacing = simulation.particle_spacing();
  const GridGeometry& g = simulation.fvm().geometry();
  long checked_steps = 0, laid_checked = 0;
  std::int64_t first_new_id = 0;  // ids from here on were laid at the last region update
  const auto check = [&](const HybridSimulation& sim, double dt) {
    const ParticleView p = *sim.particles();
    const std::vector<std::int8_t>& region = sim.cell_regions();
    std::set<std::int64_t> ids;
    std::set<std::pair<long long, long long>> positions;
    for (std::size_t n = 0; n < p.count; ++n) {
      ids.insert(p.id[n]);
      // Identical positions (to 1e-9 of the spacing) would be a duplicated particle.
      positions.insert({std::llround(p.position_x[n] / (1e-9 * spacing)),
                        std::llround(p.position_y[n] / (1e-9 * spacing))});
      if (p.region[n] == kBoundary) {
        // A boundary particle was in a boundary cell at the region update and drifted with its
        // frozen velocity for dt: undo the drift and it is there again; one laid at this update
        // (an id past every earlier one) sits exactly on a site of the lattice.
        const double x = p.position_x[n] - dt * p.velocity_x[n];
        const double y = p.position_y[n] - dt * p.velocity_y[n];
        if (p.id[n] >= first_new_id) {
          const double kx = x / spacing - 0.5, ky = y / spacing - 0.5;
          REQUIRE(std::abs(kx - std::round(kx)) < 1e-6);
          REQUIRE(std::abs(ky - std::round(ky)) < 1e-6);
          ++laid_checked;
        }
        const long cell = hybrid::containing_cell(g, x, y);
        REQUIRE(cell >= 0);
        REQUIRE(region[static_cast<std::size_t>(cell)] ==
                static_cast<std::int8_t>(CellRegion::sph_boundary));
      } else {
        // Active particles were in active cells at the region update; in one step they move
        // less than a cell, so they are still in the SPH region (never in an FVM-only cell).
        const long cell = hybrid::containing_cell(g, p.position_x[n], p.position_y[n]);
        REQUIRE(cell >= 0);
        REQUIRE(region[static_cast<std::size_t>(cell)] !=
                static_cast<std::int8_t>(CellRegion::fvm_only));
      }
    }
    REQUIRE(ids.size() == p.count);
    REQUIRE(positions.size() == p.count);
    ++checked_steps;
    first_new_id = *ids.rbegin() + 1;
  };
  // The seed code's fixed FVM step of 1e-3.
  const auto step_by = [&](int steps) {
    for (int n = 0; n < steps; ++n) {
      simulation.advance(1e-3);
      REQUIRE_FALSE(simulation.health_problem().has_value());
      check(simulation, 1e-3);
    }
  };
  const auto shock = [&](const HybridSimulation& sim) {
    return shock_radius(sph::radial_density_profile(*sim.particles(), {0.0, 0.0}, spacing), 1.0);
  };
  step_by(5);
  const double early_radius = shock(simulation);
  const hybrid::RegionCounts early = hybrid::count_regions(*simulation.grid());
  const std::size_t early_particles = simulation.particle_count();
  step_by(20);
  const double late_radius = shock(simulation);
  const hybrid::RegionCounts late = hybrid::count_regions(*simulation.grid());
  const std::size_t late_particles = simulation.particle_count();
  const double radius_ratio = late_radius / early_radius;
  const double count_ratio = static_cast<double>(late_particles) / early_particles;
  std::cout << "seed blast regions: t = 0.005: R " << early_radius << ", " << early_particles
            << " particles, " << early.sph_active << " active / " << early.sph_boundary
            << " boundary cells; t = 0.025: R " << late_radius << ", " << late_particles
            << " particles, " << late.sph_active << " active / " << late.sph_boundary
            << " boundary cells; radius ratio " << radius_ratio << ", particle ratio "
            << count_ratio << " (area ratio " << radius_ratio * radius_ratio << "), "
            << checked_steps << " steps checked\n";
  CHECK(checked_steps > 10);
  CHECK(laid_checked > 0);  // the lattice was checked on some
  // A band around the shock grows with its perimeter (ratio ~ R2/R1); a filled disc would grow
  // with the area (R2/R1)^2.
  CHECK(count_ratio < 1.25 * radius_ratio);
  CHECK(count_ratio > 0.75 * radius_ratio);
}


