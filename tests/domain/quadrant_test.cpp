// Quadrant symmetry ([domain] symmetry = "quadrant"): the quadrant x >= cx, y >= cy with mirror
// walls on its inner sides must reproduce the full domain's cells there to round-off, the charge
// cut into the same partial cells with the same energy, for the FVM and for SPH.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "domain/symmetry.hpp"
#include "hybrid/hybrid_simulation.hpp"
#include "run/fvm_simulation.hpp"
#include "run/run_loop.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_parser.hpp"
#include "sph/sph_simulation.hpp"

using namespace blast;

namespace {

/// A Sedov point blast (E = 1 per unit length, rho = 1, p = 1e-5) centred in [0, 1]^2 on
/// `cells` x `cells` cells; the charge's edge cuts cells, so the area weighting matters.
Scene sedov(int cells, DomainSymmetry symmetry) {
  Scene s;
  s.name = "sedov-quadrant";
  s.domain.cell_size = 1.0 / cells;
  s.domain.symmetry = symmetry;
  s.ambient = {1.0, 0.0, 0.0, 1e-5};
  Region charge;
  charge.shape = RegionShape::circle;
  charge.center = {0.5, 0.5};
  charge.radius = 0.07;
  charge.state = {1.0, 0.0, 0.0, 1.0};
  charge.energy = 1.0;
  s.regions.push_back(charge);
  s.time.end_time = 0.05;
  return s;
}

/// max over the quadrant's cells of |q - q_full| / max|q_full|, for each conserved variable.
double quadrant_difference(const GridGeometry& f, const ConservedFields& a, const GridGeometry& q,
                           const ConservedFields& b) {
  REQUIRE(q.nx * 2 == f.nx);
  REQUIRE(q.ny * 2 == f.ny);
  double worst = 0.0;
  for (auto [fa, fb] : {std::pair{&a.density, &b.density}, std::pair{&a.momentum_x, &b.momentum_x},
                        std::pair{&a.momentum_y, &b.momentum_y}, std::pair{&a.energy, &b.energy}}) {
    double scale = 0.0, diff = 0.0;
    for (int j = 0; j < q.ny; ++j) {
      for (int i = 0; i < q.nx; ++i) {
        const double full_value = (*fa)[f.index(i + q.nx, j + q.ny)];
        scale = std::max(scale, std::abs(full_value));
        diff = std::max(diff, std::abs((*fb)[q.index(i, j)] - full_value));
      }
    }
    worst = std::max(worst, diff / scale);
  }
  return worst;
}

double quadrant_difference(const FvmSimulation& full, const FvmSimulation& quadrant) {
  return quadrant_difference(full.solver().geometry(), full.solver().conserved(),
                             quadrant.solver().geometry(), quadrant.solver().conserved());
}

}  // namespace

TEST_CASE("the quadrant of a centred domain: its extent, cells and mirror walls", "[domain]") {
  Scene s = sedov(16, DomainSymmetry::quadrant);
  const Domain d = simulated_domain(s.domain);
  CHECK(d.x_min == 0.5);
  CHECK(d.x_max == 1.0);
  CHECK(d.y_min == 0.5);
  CHECK(d.cells_x() == 8);
  CHECK(d.boundary[static_cast<int>(Side::x_low)] == BoundaryKind::reflect);
  CHECK(d.boundary[static_cast<int>(Side::y_low)] == BoundaryKind::reflect);
  CHECK(d.boundary[static_cast<int>(Side::x_high)] == BoundaryKind::outflow);
  CHECK(symmetry_copies(s.domain) == 4);
  s.domain.symmetry = DomainSymmetry::none;
  CHECK(simulated_domain(s.domain) == s.domain);
}

TEST_CASE("FVM quadrant: the charge's cut cells and energy are the full domain's", "[domain][fvm]") {
  const FvmSimulation full(sedov(64, DomainSymmetry::none));
  const FvmSimulation quadrant(sedov(64, DomainSymmetry::quadrant));
  // The pressure of the charge comes from the energy over the area it covers (4 x the
  // quadrant's); the partial cells are averaged over the same sample points.
  CHECK(quadrant_difference(full, quadrant) < 1e-15);
  // The totals are sums over 4096 and 1024 cells in other orders: equal to the sums' rounding.
  const Totals a = full.totals(), b = quadrant.totals();
  INFO("energy: full " << a.energy << ", 4 x quadrant " << 4.0 * b.energy);
  CHECK(4.0 * b.energy == Approx(a.energy).epsilon(1e-13));
  CHECK(4.0 * b.mass == Approx(a.mass).epsilon(1e-13));
}

TEST_CASE("FVM quadrant: a Sedov blast matches the full domain to round-off", "[domain][fvm]") {
  const Scene full_scene = sedov(64, DomainSymmetry::none);
  const Scene quadrant_scene = sedov(64, DomainSymmetry::quadrant);
  FvmSimulation full(full_scene), quadrant(quadrant_scene);
  const RunSummary a = run_simulation(full_scene, full, {});
  const RunSummary b = run_simulation(quadrant_scene, quadrant, {});
  REQUIRE(a.outcome.completed);
  REQUIRE(b.outcome.completed);
  CHECK(a.steps == b.steps);
  // The shock is at r ~ (E t^2 / rho)^(1/4) = 0.22, 14 cells from the centre: the solution is
  // far from the initial state, and a wrong wall (outflow) or a wrong charge energy would
  // differ at order 1.
  const double difference = quadrant_difference(full, quadrant);
  INFO("max relative difference " << difference << " after " << a.steps << " steps");
  CHECK(difference < 1e-12);
  CHECK(4.0 * quadrant.totals().energy == Approx(full.totals().energy).epsilon(1e-12));
}

TEST_CASE("SPH quadrant: the particles of the quadrant follow the full domain's", "[domain][sph]") {
  Scene full_scene = sedov(32, DomainSymmetry::none);
  full_scene.method = Method::sph;
  full_scene.time.end_time = 1.0;
  full_scene.time.max_steps = 10;
  Scene quadrant_scene = full_scene;
  quadrant_scene.domain.symmetry = DomainSymmetry::quadrant;
  SphSimulation full(full_scene), quadrant(quadrant_scene);
  REQUIRE(run_simulation(full_scene, full, {}).steps == 10);
  REQUIRE(run_simulation(quadrant_scene, quadrant, {}).steps == 10);
  const ParticleView a = *full.particles(), b = *quadrant.particles();
  // Match the particles by their lattice site, recorded before the run from fresh copies.
  auto sites = [](const Scene& scene) {
    const SphSimulation fresh(scene);
    const ParticleView v = *fresh.particles();
    std::map<std::int64_t, std::pair<long, long>> site;
    for (std::size_t k = 0; k < v.count; ++k) {
      site[v.id[k]] = {std::lround(v.position_x[k] * 32 * 64), std::lround(v.position_y[k] * 32 * 64)};
    }
    return site;
  };
  const auto full_site = sites(full_scene), quadrant_site = sites(quadrant_scene);
  std::map<std::pair<long, long>, std::size_t> full_at;
  for (std::size_t k = 0; k < a.count; ++k) full_at[full_site.at(a.id[k])] = k;
  std::size_t matched = 0;
  double worst_density = 0.0, worst_energy = 0.0, peak_density = 0.0;
  for (std::size_t k = 0; k < b.count; ++k) {
    if (b.region[k] == static_cast<std::int8_t>(ParticleRegion::boundary)) continue;
    auto it = full_at.find(quadrant_site.at(b.id[k]));
    if (it == full_at.end()) continue;
    ++matched;
    const std::size_t f = it->second;
    peak_density = std::max(peak_density, a.density[f]);
    worst_density = std::max(worst_density, std::abs(b.density[k] - a.density[f]) / a.density[f]);
    worst_energy = std::max(worst_energy, std::abs(b.internal_energy[k] - a.internal_energy[f]) /
                                              a.internal_energy[f]);
  }
  // Every active quadrant particle has its twin, and the states agree to round-off.
  INFO("peak density " << peak_density << ", largest relative differences: density "
                       << worst_density << ", internal energy " << worst_energy);
  CHECK(matched == 16 * 16);
  CHECK(peak_density > 1.001);  // the blast has started to move the gas
  CHECK(worst_density < 1e-11);
  CHECK(worst_energy < 1e-11);
}

TEST_CASE("symmetry = \"quadrant\": a problem that is not mirror-symmetric is an error naming "
          "file, line and key", "[domain][scene]") {
  auto error_of = [](const std::string& domain, const std::string& region) {
    const std::string text = "[scene]\nname = \"q\"\n[domain]\n" + domain +
                             "[ambient]\ndensity = 1.0\npressure = 1.0\n[[region]]\n" + region +
                             "[time]\nend = 1.0\n";
    try {
      parse_scene(text, "q.toml");
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string even = "x = [0.0, 1.0]\ny = [0.0, 1.0]\ncell_size = 0.125\nsymmetry = \"quadrant\"\n";
  const std::string centred = "shape = \"circle\"\ncenter = [0.5, 0.5]\nradius = 0.1\ndensity = 1.0\npressure = 2.0\n";
  CHECK(error_of(even, centred) == "no error");
  CHECK_THAT(error_of("x = [0.0, 1.0]\ny = [0.0, 1.0]\ncell_size = 0.2\nsymmetry = \"quadrant\"\n", centred),
             Catch::Contains("q.toml:7: [domain] symmetry = \"quadrant\" needs an even number of "
                             "cells along x (the centre must be a cell face), got 5"));
  CHECK_THAT(error_of(even + "boundary_x_high = \"reflect\"\n", centred),
             Catch::Contains("q.toml:8: [domain] symmetry = \"quadrant\" needs the same boundary on "
                             "both x sides (a mirror-symmetric problem), got outflow (low) and "
                             "reflect (high)"));
  CHECK_THAT(error_of(even, "shape = \"circle\"\ncenter = [0.25, 0.5]\nradius = 0.1\ndensity = 1.0\npressure = 2.0\n"),
             Catch::Contains("q.toml:13: [region.0] center = [0.25, 0.5] must be the domain centre [0.5, 0.5]"));
  CHECK_THAT(error_of(even, "shape = \"half-plane\"\npoint = [0.5, 0.5]\nnormal = [1.0, 0.0]\ndensity = 1.0\npressure = 2.0\n"),
             Catch::Contains("q.toml:12: [region.0] a half-plane is not mirror-symmetric"));
  CHECK_THAT(error_of(even, centred + "velocity_x = 1.0\n"),
             Catch::Contains("q.toml:17: [region.0] velocity_x = 1 must be 0 with [domain] symmetry"));
}

TEST_CASE("hybrid quadrant: the grid of the quadrant follows the full domain's",
          "[domain][hybrid]") {
  // scenes/seed-blast.toml (50 x 50 coarse cells, particles at 0.01, p = 1000 in r < 0.1),
  // five FVM steps with their SPH sub-steps, on the full domain and on its quadrant, with the
  // seed code's Eq. 24 deposit and with the conservative one of the blast scenes (whose budget
  // correction must leave the momentum normal to a mirror alone: it gave 7.1e-3 here).
  std::ifstream file(std::string(BLAST_SOURCE_DIR) + "/scenes/seed-blast.toml");
  std::stringstream text;
  text << file.rdbuf();
  for (const char* deposit : {"\"primitive-average\"", "\"conservative\""}) {
    const std::vector<std::string> five_steps{"time.end=5e-3",
                                              std::string("hybrid.deposit=") + deposit};
    std::vector<std::string> quadrant_steps = five_steps;
    quadrant_steps.push_back("domain.symmetry=\"quadrant\"");
    const Scene full_scene = parse_scene(text.str(), "seed-blast.toml", five_steps);
    const Scene quadrant_scene = parse_scene(text.str(), "seed-blast.toml", quadrant_steps);
    HybridSimulation full(full_scene), quadrant(quadrant_scene);
    REQUIRE(run_simulation(full_scene, full, {}).steps == 5);
    REQUIRE(run_simulation(quadrant_scene, quadrant, {}).steps == 5);
    const GridView a = *full.grid(), b = *quadrant.grid();
    const double worst = quadrant_difference(*a.geometry, *a.conserved, *b.geometry, *b.conserved);
    const double peak =
        *std::max_element(a.conserved->density.begin(), a.conserved->density.end());
    std::cout << "hybrid quadrant of seed-blast after 5 steps, deposit " << deposit
              << ": largest difference " << worst
              << " (relative to each field's largest value), peak density " << peak << "\n";
    INFO("deposit " << deposit);
    CHECK(peak > 1.5);  // the shell has formed
    // Measured 1.6e-10 and 1.1e-10 (the full run is itself mirror-symmetric to about 1e-10).
    CHECK(worst < 1e-9);
  }
}
