// The ideal-gas EOS and the conserved <-> primitive conversion.
#include <catch2/catch.hpp>

#include <random>

#include "eos/ideal_gas.hpp"

using blast::IdealGas;

TEST_CASE("conserved -> primitive -> conserved round-trips to the last bits", "[eos]") {
  const IdealGas gas{1.4};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> log_scale(-6.0, 6.0), velocity(-100.0, 100.0);
  for (int n = 0; n < 10000; ++n) {
    const blast::Primitive q{std::pow(10.0, log_scale(rng)), velocity(rng), velocity(rng),
                             std::pow(10.0, log_scale(rng))};
    const blast::Conserved u = gas.to_conserved(q);
    const blast::Conserved back = gas.to_conserved(gas.to_primitive(u));
    // Density and momenta survive exactly or to one rounding; the energy to a few roundings
    // relative to the larger of its kinetic and thermal parts.
    REQUIRE(back.density == u.density);
    REQUIRE(back.momentum_x == Approx(u.momentum_x).epsilon(4e-16));
    REQUIRE(back.momentum_y == Approx(u.momentum_y).epsilon(4e-16));
    REQUIRE(back.energy == Approx(u.energy).epsilon(4e-16));
  }
}

TEST_CASE("primitive -> conserved -> primitive keeps the pressure where it is resolvable",
          "[eos]") {
  const IdealGas gas{5.0 / 3.0};
  const blast::Primitive q{2.0, 0.5, -0.25, 3.0};
  const blast::Primitive back = gas.to_primitive(gas.to_conserved(q));
  CHECK(back.density == q.density);
  CHECK(back.velocity_x == q.velocity_x);
  CHECK(back.velocity_y == q.velocity_y);
  CHECK(back.pressure == Approx(q.pressure).epsilon(1e-15));
  CHECK(gas.sound_speed(2.0, 3.0) == Approx(std::sqrt(5.0 / 3.0 * 1.5)));
  CHECK(gas.pressure(2.0, gas.specific_internal_energy(2.0, 3.0)) == Approx(3.0));
}
