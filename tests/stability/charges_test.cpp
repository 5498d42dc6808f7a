// The paper's charges (Myers et al. 2024, Table 1; scenes/blast-1kt-*.toml, blast-10kt-*.toml):
// 1 kt (pressure ratio 2e8 to the ambient) and 10 kt (1.2e9), FVM, SPH and hybrid at the
// shipped (full) resolution, through the Eq. 25 schedule (dt_n = dt_initial n^2 until 18 us,
// about 95 steps for 1 kt and 120 for 10 kt, then CFL): the FVM for 200 steps; SPH and the
// hybrid for 200 steps or to 30 us, whichever comes first, so that all of the schedule and
// some CFL steps after it are run. (200 steps took SPH to 134 us and 46 us, 4 minutes of the
// suite; the hybrid's steps are coarse FVM steps, each sub-cycled by many SPH steps, and 200 of
// them reach 655 us for 1 kt and 191 us for 10 kt, over 10 minutes each.) Each must stay
// physical in every cell and particle and keep its energy: the ambient gas at the open edges is
// at rest, so nothing flows out, and what the growing domains (FVM, SPH) add is ambient gas.
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "methods/simulation_factory.hpp"
#include "run/run_loop.hpp"
#include "scene/scene_parser.hpp"
#include "stability_checks.hpp"

using namespace blast;
using namespace blast::stability;

namespace {

/// The area the state covers: the grid's, else the active particles' (one spacing^2 each at
/// the ambient density, which is how the SPH lattice is laid).
double covered_area(const Simulation& simulation, double spacing) {
  if (const auto grid = simulation.grid()) {
    const GridGeometry& g = *grid->geometry;
    return g.nx * g.dx * g.ny * g.dy;
  }
  const ParticleView p = *simulation.particles();
  std::size_t active = 0;
  for (std::size_t n = 0; n < p.count; ++n)
    active += p.region[n] != static_cast<std::int8_t>(ParticleRegion::boundary);
  return active * spacing * spacing;
}

/// Runs the charge; returns the simulation's counters (for the tests that look at them).
std::vector<std::pair<std::string, double>> check_charge(
    const std::string& file, double end_time = 0.0,
    const std::vector<std::string>& overrides = {}) {
  Scene scene = load_scene(std::string(BLAST_SOURCE_DIR) + "/scenes/" + file, overrides);
  scene.time.max_steps = 200;
  if (end_time > 0.0) {
    scene.time.end_time = end_time;
    scene.output.times.clear();
  }
  auto simulation = make_simulation(scene);
  const double spacing = scene.method == Method::sph && scene.sph.particle_spacing
                             ? *scene.sph.particle_spacing
                             : scene.domain.cell_size;
  const double ambient_energy = scene.ambient.pressure / (scene.gamma - 1.0);  // per area
  const Totals before = simulation->totals();
  const double area_before = covered_area(*simulation, spacing);
  const RunSummary summary = run_simulation(scene, *simulation, {});
  INFO(file << ": " << summary.outcome.failure);
  REQUIRE(summary.outcome.failure.empty());
  if (end_time > 0.0) {
    REQUIRE((summary.steps == 200 || summary.time == end_time));
  } else {
    REQUIRE(summary.steps == 200);
  }
  require_physical(*simulation);
  const Totals after = simulation->totals();
  const double added = ambient_energy * (covered_area(*simulation, spacing) - area_before);
  const double energy_change = std::abs((after.energy - added) / before.energy - 1.0);
  const double raw_change = std::abs(after.energy / before.energy - 1.0);
  std::cout << file << ": " << summary.steps << " steps to t = " << summary.time
            << " s, relative energy change " << energy_change << " (" << raw_change
            << " before the added ambient gas)\n";
  CHECK(energy_change < 1e-9);
  return simulation->counters();
}

double counter(const std::vector<std::pair<std::string, double>>& counters,
               const std::string& name) {
  for (const auto& [key, value] : counters) {
    if (key == name) return value;
  }
  FAIL("no counter " << name);
  return 0.0;
}

}  // namespace

TEST_CASE("the 1 kt and 10 kt charges, FVM: 200 steps of the Eq. 25 schedule", "[stability][fvm]") {
  check_charge("blast-1kt-fvm.toml");
  check_charge("blast-10kt-fvm.toml");
}

// The 1 kt charge (r = 0.288 m) in one 80 cm cell of a fixed 100 m box, 125^2 cells: the
// cell holds 41 % charge (408 kg/m^3, 8.6e12 Pa) among ambient cells. The second-order step
// emptied it to a negative pressure at step 69 (t = 7.0 us: cell (62, 62), density 10.1,
// pressure -1.49e8 Pa); CtuSolver now redoes such a step as two first-order half steps (46 of
// the 202 steps to 631 us, where the radius is 2.0 % inside the radial reference's).
TEST_CASE("FVM: a charge inside one coarse cell through the Eq. 25 schedule", "[stability][fvm]") {
  const auto counters =
      check_charge("blast-1kt-fvm.toml", 0.0,
                   {"domain_growth.enabled=false", "domain.cell_size=0.8", "domain.x=[-50.0,50.0]",
                    "domain.y=[-50.0,50.0]"});
  CHECK(counter(counters, "fvm steps redone first order (a cell went non-physical)") > 0.0);
}

TEST_CASE("the 1 kt charge with SPH through the Eq. 25 schedule to 30 us", "[stability][sph]") {
  check_charge("blast-1kt-sph.toml", 30e-6);
}

TEST_CASE("the 10 kt charge with SPH through the Eq. 25 schedule to 30 us", "[stability][sph]") {
  check_charge("blast-10kt-sph.toml", 30e-6);
}

// Before the charge's particles were split ([sph] split_mass_ratio), the 10 kt hybrid stopped
// non-physical after step 86 (t = 6.74 us: cell (60, 57), pressure -7.8e8 Pa, velocity
// 7.6e5 m/s).
TEST_CASE("the 1 kt charge with the hybrid through the Eq. 25 schedule to 30 us",
          "[stability][hybrid]") {
  check_charge("blast-1kt-hybrid.toml", 30e-6);
}

TEST_CASE("the 10 kt charge with the hybrid through the Eq. 25 schedule to 30 us",
          "[stability][hybrid]") {
  check_charge("blast-10kt-hybrid.toml", 30e-6);
}
