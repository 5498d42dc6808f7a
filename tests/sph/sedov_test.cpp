// The cylindrical Sedov-Taylor blast in particles: shock radius against
// R = (E t^2 / (alpha rho0))^(1/4) (sim/reference/sedov_taylor).
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>

#include "reference/sedov_taylor.hpp"
#include "sph/particle_probes.hpp"
#include "sph_test_util.hpp"

using namespace blast;

TEST_CASE("SPH Sedov shock radius within 3% of Sedov-Taylor", "[sph][sedov]") {
  // PySPH's Sedov set-up (its sedov example: g1 = 0.1, the paper's code for Sedov too), as the
  // quarter x, y > 0 of the blast with reflecting walls on the axes (4,096 particles, 1/128 as the
  // FVM test, instead of 16,384; the mirror ghosts supply the other three quarters). The quarter
  // holds E/4 with E = 1 per unit length, rho = 1, p = 1e-5, t = 0.1: R = 0.3195.
  Scene s;
  s.name = "sedov-quarter";
  s.method = Method::sph;
  s.domain.x_min = s.domain.y_min = 0.0;
  s.domain.x_max = s.domain.y_max = 0.5;
  s.domain.cell_size = 1.0 / 128.0;
  s.domain.boundary = {BoundaryKind::reflect, BoundaryKind::outflow, BoundaryKind::reflect,
                       BoundaryKind::outflow};
  s.ambient = {1.0, 0.0, 0.0, 1e-5};
  Region charge;
  charge.shape = RegionShape::circle;
  charge.center = {0.0, 0.0};
  charge.radius = 0.01;
  charge.state = {1.0, 0.0, 0.0, 1.0};
  charge.energy = 0.25;
  charge.subsamples = 32;
  s.regions.push_back(charge);
  s.sph.conduction_g1 = 0.1;
  s.time.end_time = 0.1;

  SphSimulation simulation(s);
  const RunSummary summary = testing::run_to_end(s, simulation);
  REQUIRE(summary.outcome.completed);
  const ParticleView p = *simulation.particles();
  const RadialProfile profile = sph::radial_density_profile(p, {0.0, 0.0}, 1.0 / 128.0);
  const double measured = shock_radius(profile, 1.0);
  const double exact = sedov_taylor_radius(1.0, 1.0, 0.1, 1.4);
  const PeakDensity peak = sph::peak_density(p, {0.0, 0.0});
  std::cout << "SPH Sedov: shock radius " << measured << ", Sedov-Taylor " << exact
            << ", peak density " << peak.density << " at r = " << peak.radius << " ("
            << summary.steps << " steps)\n";
  CHECK(std::abs(measured - exact) / exact < 0.03);
  // The shell is resolved enough to be a shock, not a smeared wave (exact jump 6, PySPH's GSPH
  // reaches about half of it at this resolution).
  CHECK(peak.density > 2.5);
}
