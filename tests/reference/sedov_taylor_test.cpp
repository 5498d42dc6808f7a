// The computed Sedov-Taylor solution against published constants and its own jump conditions.
#include "reference/sedov_taylor.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

using namespace blast;

TEST_CASE("the cylindrical Sedov alpha matches the published value", "[reference][sedov]") {
  // Kamm & Timmes (2007), cylindrical, gamma = 1.4: alpha = 0.9840 (E = alpha rho0 R^4 / t^2).
  CHECK(sedov_cylindrical_alpha(1.4) == Approx(0.9840).epsilon(2e-3));
}

TEST_CASE("the Sedov profile has the strong-shock jump and the blast energy",
          "[reference][sedov]") {
  const double gamma = 1.4, energy = 2.5, rho0 = 1.3, time = 0.2;
  const SedovTaylorSolution sedov(gamma, energy, rho0);
  const double radius = sedov.shock_radius(time);
  const double shock_speed = 0.5 * radius / time;
  // Just inside the shock: the strong-shock Rankine-Hugoniot state.
  const Primitive behind = sedov.at_radius(radius * (1.0 - 1e-9), time);
  CHECK(behind.density == Approx(rho0 * (gamma + 1.0) / (gamma - 1.0)).epsilon(1e-6));
  CHECK(behind.velocity_x == Approx(2.0 * shock_speed / (gamma + 1.0)).epsilon(1e-6));
  CHECK(behind.pressure ==
        Approx(2.0 * rho0 * shock_speed * shock_speed / (gamma + 1.0)).epsilon(1e-6));
  CHECK(sedov.at_radius(radius * 1.01, time).density == rho0);
  // Integrating the profile over the disc gives back E (midpoint rule in r).
  const int n = 20000;
  double total = 0.0;
  for (int k = 0; k < n; ++k) {
    const double r = (k + 0.5) * radius / n;
    const Primitive q = sedov.at_radius(r, time);
    total += 2.0 * std::numbers::pi * r * (radius / n) *
             (0.5 * q.density * q.velocity_x * q.velocity_x + q.pressure / (gamma - 1.0));
  }
  CHECK(total == Approx(energy).epsilon(2e-3));
  // The density vanishes towards the centre; the pressure stays finite (about 0.3 of the
  // post-shock pressure for gamma = 1.4).
  CHECK(sedov.at_radius(0.02 * radius, time).density < 1e-3 * behind.density);
  CHECK(sedov.at_radius(0.02 * radius, time).pressure > 0.2 * behind.pressure);
}
