// Noh's implosion in 2D (Noh 1987): gamma 5/3, cold gas at unit speed toward the origin. The
// shock moves out at 1/3; behind it rho = rho0 ((gamma + 1) / (gamma - 1))^2 = 16.
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>

#include "sph_test_util.hpp"

using namespace blast;

TEST_CASE("SPH Noh: post-shock density within 10% of 16", "[sph][noh]") {
  // PySPH's noh example (spacing 0.02, t = 0.6, kernel factor 1.5; its fixed dt 1e-3 doubled
  // here, still c dt / h < 0.2 behind the shock), on the quarter x, y > 0 with reflecting walls
  // on the axes, out to 0.9 (the gas that reaches the shock by t = 0.6 starts within 0.8):
  // 2,025 particles.
  Scene s;
  s.name = "noh-quarter";
  s.method = Method::sph;
  s.gamma = 5.0 / 3.0;
  s.domain.x_min = s.domain.y_min = 0.0;
  s.domain.x_max = s.domain.y_max = 0.9;
  s.domain.cell_size = 0.02;
  s.domain.boundary = {BoundaryKind::reflect, BoundaryKind::outflow, BoundaryKind::reflect,
                       BoundaryKind::outflow};
  s.ambient = {1.0, 0.0, 0.0, 1e-6};
  s.sph.radial_velocity = -1.0;
  s.sph.radial_center = std::array<double, 2>{0.0, 0.0};
  s.time.end_time = 0.6;
  s.time.fixed_dt = 2e-3;

  SphSimulation simulation(s);
  const RunSummary summary = testing::run_to_end(s, simulation);
  REQUIRE(summary.outcome.completed);
  // Mean density between 0.3 and 0.8 of the shock radius 0.2: away from the origin (wall
  // heating) and from the smeared front.
  const ParticleView p = *simulation.particles();
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < p.count; ++i) {
    const double r = std::hypot(p.position_x[i], p.position_y[i]);
    if (r > 0.06 && r < 0.16) sum += p.density[i], ++count;
  }
  REQUIRE(count > 50);
  const double post_shock = sum / count;
  std::cout << "SPH Noh: post-shock density " << post_shock << " (" << count
            << " particles, exact 16)\n";
  CHECK(std::abs(post_shock - 16.0) / 16.0 < 0.10);
}
