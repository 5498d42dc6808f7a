// The cylindrical Sedov-Taylor blast: shock radius against R = (E t^2 / (alpha rho0))^(1/4).
#include <catch2/catch.hpp>

#include <iostream>

#include "reference/sedov_taylor.hpp"
#include "run/probes.hpp"
#include "scene_builders.hpp"

using namespace blast;

TEST_CASE("Sedov shock radius within 2% of Sedov-Taylor", "[fvm][sedov]") {
  // Pyro2's set-up (fvm-scheme-notes.md): [0,1]^2, rho 1, p 1e-5, E = 1 in r < 0.01, t = 0.1.
  const Scene scene = testing::blast_scene(128, 1.0, 0.1);
  FvmSimulation simulation(scene);
  const RunSummary summary = testing::run_to_end(scene, simulation);
  REQUIRE(summary.outcome.completed);
  const GridGeometry& g = simulation.solver().geometry();
  const RadialProfile profile =
      radial_density_profile(g, simulation.solver().conserved(), {0.5, 0.5}, g.dx);
  const double measured = shock_radius(profile, 1.0);
  const double exact = sedov_taylor_radius(1.0, 1.0, 0.1, 1.4);
  std::cout << "Sedov: shock radius " << measured << ", Sedov-Taylor " << exact << " ("
            << summary.steps << " steps)\n";
  CHECK(std::abs(measured - exact) / exact < 0.02);
}
