// Toro's five Riemann problems (Toro 2009, Table 4.1; scenes/toro-N.toml) laid out in
// particles: each must run to its end time with finite positions and velocities and positive
// density and pressure (the run loop's health check after every step), and stay near the
// exact solution.
#include <catch2/catch.hpp>
#include <iostream>
#include <string>

#include "reference/riemann_reference.hpp"
#include "scene/scene_parser.hpp"
#include "sph/particle_probes.hpp"
#include "sph_test_util.hpp"

using namespace blast;

TEST_CASE("SPH is stable on Toro's tests 1-5", "[sph][toro][stability]") {
  // 200 particles along the tube (one row, periodic across), the shipped scenes' states.
  for (int test = 1; test <= 5; ++test) {
    INFO("Toro test " << test);
    Scene scene = load_scene(std::string(BLAST_SOURCE_DIR) + "/scenes/toro-" +
                             std::to_string(test) + ".toml");
    scene.method = Method::sph;
    const double dx = (scene.domain.x_max - scene.domain.x_min) / 200.0;
    scene.domain.cell_size = dx;
    scene.domain.y_min = 0.0, scene.domain.y_max = dx;
    scene.domain.boundary[2] = scene.domain.boundary[3] = BoundaryKind::periodic;
    SphSimulation simulation(scene);
    const RunSummary summary = testing::run_to_end(scene, simulation);
    INFO(summary.outcome.failure);
    REQUIRE(summary.outcome.completed);
    const ParticleView p = *simulation.particles();
    for (std::size_t i = 0; i < p.count; ++i) {
      REQUIRE(p.density[i] > 0.0);
      REQUIRE(p.pressure[i] > 0.0);
    }
    const RiemannReference exact(scene);
    const double l1 = sph::density_l1_error(
        p, [&](double x, double y) { return exact.at(x, y, summary.time).density; },
        scene.domain.x_min, scene.domain.x_max);
    std::cout << "SPH Toro test " << test << ": " << summary.steps << " steps, L1 density error "
              << l1 << "\n";
    // Tests 1-3 have gas at rest at both ends: a regression guard at twice the measured error
    // (7.5e-3, 1.7e-2, 0.10). Tests 4 and 5 stream through the ends, where frozen boundary
    // particles cannot supply inflow (the hybrid's FVM does): stability only.
    const double bound[] = {0.015, 0.035, 0.2};
    if (test <= 3) CHECK(l1 < bound[test - 1]);
  }
}
