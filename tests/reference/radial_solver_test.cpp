// The 1D cylindrical reference solver: equilibrium, conservation and the Sedov-Taylor blast.
#include "reference/radial_solver.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>
#include <numbers>

#include "reference/sedov_taylor.hpp"

using namespace blast;

TEST_CASE("gas at rest with uniform pressure stays exactly at rest", "[reference][radial]") {
  RadialSolver solver(1.4, 1.0, 200, [](double) { return Primitive{1.3, 0.0, 0.0, 2.0}; });
  solver.advance_to(0.5);
  const RadialProfile1D p = solver.profile();
  for (std::size_t k = 0; k < p.radius.size(); ++k) {
    REQUIRE(std::abs(p.velocity[k]) < 1e-13);
    REQUIRE(p.pressure[k] == Approx(2.0).epsilon(1e-13));
  }
}

TEST_CASE("the radial solver conserves mass and energy while the waves stay inside",
          "[reference][radial]") {
  auto charge = [](double r) {
    return r < 0.1 ? Primitive{1.0, 0.0, 0.0, 100.0} : Primitive{1.0, 0.0, 0.0, 0.1};
  };
  RadialSolver solver(1.4, 1.0, 400, charge);
  const double mass = solver.total_mass(), energy = solver.total_energy();
  solver.advance_to(0.03);  // the shock is at r ~ 0.45
  CHECK(solver.total_mass() == Approx(mass).epsilon(1e-13));
  CHECK(solver.total_energy() == Approx(energy).epsilon(1e-13));
}

TEST_CASE("a point blast on the radial grid follows Sedov-Taylor", "[reference][radial]") {
  // E = 1 per unit length in r < 0.01 (the 2D Sedov scene), rho 1, p 1e-5, t = 0.1.
  const double gamma = 1.4, radius = 0.01;
  const double pressure = (gamma - 1.0) * 1.0 / (std::numbers::pi * radius * radius);
  auto blast = [&](double r) {
    return r < radius ? Primitive{1.0, 0.0, 0.0, pressure} : Primitive{1.0, 0.0, 0.0, 1e-5};
  };
  RadialSolver solver(gamma, 0.5, 1000, blast);
  solver.advance_to(0.1);
  const SedovTaylorSolution sedov(gamma, 1.0, 1.0);
  const double exact = sedov.shock_radius(0.1);
  std::cout << "radial Sedov: peak at " << solver.peak_density_radius() << ", Sedov-Taylor "
            << exact << ", " << solver.steps() << " steps\n";
  CHECK(solver.peak_density_radius() == Approx(exact).epsilon(0.01));
  // The profile between 0.3 R and 0.95 R against the similarity solution.
  const RadialProfile1D p = solver.profile();
  double error = 0.0, norm = 0.0;
  for (std::size_t k = 0; k < p.radius.size(); ++k) {
    if (p.radius[k] < 0.3 * exact || p.radius[k] > 0.95 * exact) continue;
    const Primitive q = sedov.at_radius(p.radius[k], 0.1);
    error += std::abs(p.pressure[k] - q.pressure);
    norm += q.pressure;
  }
  std::cout << "radial Sedov: relative L1 pressure error inside the shock " << error / norm << "\n";
  CHECK(error / norm < 0.02);
}
