// The growing domain with particles (paper sec. 5.1, sph/lattice_growth.hpp): a Sedov blast on
// a quadrant, growing from a small square, against the same run on the whole quadrant.
#include <catch2/catch.hpp>

#include <cmath>

#include "run/run_loop.hpp"
#include "sph/particle_probes.hpp"
#include "sph/sph_simulation.hpp"

using namespace blast;

namespace {

/// Sedov (E = 1, rho = 1, p = 1e-5) centred in [-1, 1]^2, simulated on the quadrant at 1/64.
Scene sedov_quadrant(bool growing) {
  Scene s;
  s.name = "sph-growth";
  s.method = Method::sph;
  s.domain.x_min = s.domain.y_min = -1.0;
  s.domain.x_max = s.domain.y_max = 1.0;
  s.domain.cell_size = 1.0 / 64;
  s.domain.symmetry = DomainSymmetry::quadrant;
  s.ambient = {1.0, 0.0, 0.0, 1e-5};
  Region charge;
  charge.shape = RegionShape::circle;
  charge.center = {0.0, 0.0};
  charge.radius = 0.02;
  charge.state = {1.0, 0.0, 0.0, 1.0};
  charge.energy = 1.0;
  charge.subsamples = 32;
  s.regions.push_back(charge);
  s.probes.center = std::array<double, 2>{0.0, 0.0};
  s.time.end_time = 0.03;  // the shock at r ~ 0.17
  s.growth.enabled = growing;
  s.growth.initial_size = 0.25;
  s.growth.increments = {0.125};
  s.growth.limits = {};
  return s;
}

double active_mass(const ParticleView& p) {
  double mass = 0.0;
  for (std::size_t k = 0; k < p.count; ++k) {
    if (p.region[k] != static_cast<std::int8_t>(ParticleRegion::boundary)) mass += p.mass[k];
  }
  return mass;
}

}  // namespace

TEST_CASE("SPH growing domain: rows added as the shock nears the edge, the blast unchanged",
          "[domain][sph]") {
  const Scene growing_scene = sedov_quadrant(true), fixed_scene = sedov_quadrant(false);
  SphSimulation growing(growing_scene), fixed(fixed_scene);
  const Domain first = growing.current_box();
  CHECK(first.x_min == 0.0);
  // The quadrant of the first square would end at 0.125; the charge (r = 0.02) and its margin
  // of 10 spacings need 0.1875, and the mirror walls' ghosts of the charge's particles (large
  // h: heavy particles among light ones) twice their reach: 0.3125 (the size 0.625).
  CHECK(first.x_max == 0.3125);
  CHECK(first.boundary[static_cast<int>(Side::x_low)] == BoundaryKind::reflect);
  REQUIRE(run_simulation(growing_scene, growing, {}).outcome.completed);
  REQUIRE(run_simulation(fixed_scene, fixed, {}).outcome.completed);
  std::string events;
  for (const auto& e : growing.events()) events += e + "\n";
  INFO(events);
  CHECK(growing.events().size() >= 2);
  const Domain last = growing.current_box();
  CHECK(last.x_max < 1.0);  // still smaller than the quadrant: the comparison is fair

  const ParticleView a = *growing.particles(), b = *fixed.particles();
  // Mass: the growing run holds the fixed run's gas inside its box (lattice squares of mass
  // rho dx^2, none lost), the fixed run has the ambient squares outside it as well.
  const double outside = 1.0 - (last.x_max - last.x_min) * (last.y_max - last.y_min);
  CHECK(active_mass(a) + outside * 1.0 == Approx(active_mass(b)).epsilon(1e-12));
  // The blast: shock radius and peak density as on the whole quadrant. Not bit for bit: the
  // neighbour sums run over other particle orders, and at the window's edge the frozen rows
  // hold the exact ambient state while the moving particles next to them have the lattice's
  // summation density, a small pressure step that the whole quadrant only has at its far edge.
  // Measured: radii 0.168213 and 0.168204, peak densities 1.93154 and 1.92971 (0.09 %; the
  // peak is one particle's density, the noisiest number of the blast).
  const double radius_a = shock_radius(sph::radial_density_profile(a, {0.0, 0.0}, 1.0 / 64), 1.0);
  const double radius_b = shock_radius(sph::radial_density_profile(b, {0.0, 0.0}, 1.0 / 64), 1.0);
  const double peak_a = sph::peak_density(a, {0.0, 0.0}).density;
  const double peak_b = sph::peak_density(b, {0.0, 0.0}).density;
  INFO("shock radius " << radius_a << " (growing) vs " << radius_b << ", peak density " << peak_a
                       << " vs " << peak_b);
  CHECK(radius_b > 0.1);
  CHECK(std::abs(radius_a - radius_b) < 0.1 / 64);
  CHECK(peak_a == Approx(peak_b).epsilon(5e-3));
}
