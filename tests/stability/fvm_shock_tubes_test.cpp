// Hard 1D cases for the FVM (issue 8): Toro's five Riemann problems in x and in y, and LeBlanc's
// shock tube. Each runs to its end time (a non-physical cell would stop it), conserves the totals
// exactly up to the fluxes through the two outflow ends, and stays close to the exact solution.
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>

#include "fvm/initial_conditions.hpp"
#include "reference/riemann_reference.hpp"
#include "riemann/riemann_types.hpp"
#include "run/fvm_simulation.hpp"
#include "run/run_loop.hpp"

using namespace blast;

namespace {

struct ShockTube {
  const char* name;
  GasState left, right;
  double length, interface, end_time, gamma;
  int cells;
  double l1_bound;  ///< mean |rho - rho_exact|, measured value + headroom (see the test)
};

Scene tube_scene(const ShockTube& t, bool along_x) {
  Scene s;
  s.name = t.name;
  s.gamma = t.gamma;
  const double dx = t.length / t.cells;
  s.domain.cell_size = dx;
  s.domain.x_max = along_x ? t.length : 4 * dx;
  s.domain.y_max = along_x ? 4 * dx : t.length;
  s.ambient = t.left;
  Region right;
  right.shape = RegionShape::half_plane;
  right.point =
      along_x ? std::array<double, 2>{t.interface, 0.0} : std::array<double, 2>{0.0, t.interface};
  right.normal = along_x ? std::array<double, 2>{1.0, 0.0} : std::array<double, 2>{0.0, 1.0};
  right.state = t.right;
  if (!along_x) std::swap(right.state.velocity_x, right.state.velocity_y);
  if (!along_x) std::swap(s.ambient.velocity_x, s.ambient.velocity_y);
  s.regions.push_back(right);
  s.fvm.limiter = SlopeLimiter::mc;
  s.time.end_time = t.end_time;
  s.reference.kind = ReferenceKind::riemann;
  s.reference.direction = along_x ? "x" : "y";
  s.reference.position = t.interface;
  return s;
}

/// The flux of a uniform state through a face of normal +axis.
Totals uniform_flux(const GasState& q, double gamma, bool along_x) {
  const double un = along_x ? q.velocity_x : q.velocity_y;
  const double energy =
      q.pressure / (gamma - 1.0) +
      0.5 * q.density * (q.velocity_x * q.velocity_x + q.velocity_y * q.velocity_y);
  Totals f;
  f.mass = q.density * un;
  f.momentum_x = q.density * un * q.velocity_x + (along_x ? q.pressure : 0.0);
  f.momentum_y = q.density * un * q.velocity_y + (along_x ? 0.0 : q.pressure);
  f.energy = un * (energy + q.pressure);
  return f;
}

void check_tube(const ShockTube& t, bool along_x) {
  const Scene scene = tube_scene(t, along_x);
  FvmSimulation simulation(scene);
  const Totals before = simulation.totals();
  const RunSummary summary = run_simulation(scene, simulation, {});
  INFO(t.name << (along_x ? " along x" : " along y") << ": " << summary.outcome.failure);
  REQUIRE(summary.outcome.completed);

  // Totals change only by the constant fluxes of the initial states through the two ends (the
  // waves have not reached them): d(total)/dt = -width (F(U_right) - F(U_left)).
  GasState left = scene.ambient, right = scene.regions[0].state;
  const double width = 4 * scene.domain.cell_size;
  const Totals f_left = uniform_flux(left, t.gamma, along_x);
  const Totals f_right = uniform_flux(right, t.gamma, along_x);
  const Totals after = simulation.totals();
  const double time = summary.time;
  auto expected = [&](double b, double fl, double fr) { return b - time * width * (fr - fl); };
  const double scale_mass = before.mass, scale_energy = before.energy;
  const double scale_momentum = before.mass * std::sqrt(before.energy / before.mass);
  CHECK(std::abs(after.mass - expected(before.mass, f_left.mass, f_right.mass)) <=
        1e-12 * scale_mass);
  CHECK(std::abs(after.energy - expected(before.energy, f_left.energy, f_right.energy)) <=
        1e-12 * scale_energy);
  const double mx = expected(before.momentum_x, f_left.momentum_x, f_right.momentum_x);
  const double my = expected(before.momentum_y, f_left.momentum_y, f_right.momentum_y);
  CHECK(std::abs(after.momentum_x - mx) <= 1e-12 * scale_momentum);
  CHECK(std::abs(after.momentum_y - my) <= 1e-12 * scale_momentum);

  std::cout << t.name << " conservation error (relative): mass "
            << std::abs(after.mass - expected(before.mass, f_left.mass, f_right.mass)) / scale_mass
            << ", energy "
            << std::abs(after.energy - expected(before.energy, f_left.energy, f_right.energy)) /
                   scale_energy
            << "\n";
  const double l1 = density_l1_error(scene, simulation.solver().geometry(),
                                     simulation.solver().conserved(), time);
  std::cout << t.name << (along_x ? " x" : " y") << ": " << summary.steps
            << " steps, L1 density error " << l1 << "\n";
  CHECK(l1 < t.l1_bound);
}

}  // namespace

// Toro (2009), Table 4.1 and the end times of sec. 4.3.3; cells of 0.005. Test 3's rarefaction
// head reaches x = 0.05 by t = 0.012, close enough to the left end for its numerical smear to
// touch the boundary flux, so test 3 gets a longer tube (the same waves, 0.1 more room on each
// side). The L1 bounds are the errors measured with this scheme (MC limiter, HLLC: 2.43e-3,
// 3.24e-3, 6.48e-2, 7.20e-2, 2.26e-1) plus 30%: tests 3-5 have thin dense shells that 200 cells
// smear, hence the large values.
TEST_CASE("Toro's five Riemann problems stay physical, conservative and accurate, in x and y",
          "[stability][fvm]") {
  const ShockTube tubes[] = {
      {"toro-1", {1.0, 0.0, 0.0, 1.0}, {0.125, 0.0, 0.0, 0.1}, 1.0, 0.5, 0.25, 1.4, 200, 3.2e-3},
      {"toro-2", {1.0, -2.0, 0.0, 0.4}, {1.0, 2.0, 0.0, 0.4}, 1.0, 0.5, 0.15, 1.4, 200, 4.2e-3},
      {"toro-3", {1.0, 0.0, 0.0, 1000.0}, {1.0, 0.0, 0.0, 0.01}, 1.2, 0.6, 0.012, 1.4, 240, 8.4e-2},
      {"toro-4", {1.0, 0.0, 0.0, 0.01}, {1.0, 0.0, 0.0, 100.0}, 1.0, 0.5, 0.035, 1.4, 200, 9.4e-2},
      {"toro-5",
       {5.99924, 19.5975, 0.0, 460.894},
       {5.99242, -6.19633, 0.0, 46.0950},
       1.0,
       0.5,
       0.035,
       1.4,
       200,
       2.9e-1},
  };
  for (const ShockTube& t : tubes) {
    check_tube(t, true);
    check_tube(t, false);
  }
}

TEST_CASE("LeBlanc's shock tube (density ratio 1e3, pressure ratio 1e9) stays physical",
          "[stability][fvm]") {
  // LeBlanc: gamma 5/3, rho e = 0.1 | 1e-10 on [0, 9] with the interface at 3, t = 6
  // (Loubere & Shashkov 2005). p = (gamma - 1) rho e.
  const double gamma = 5.0 / 3.0;
  const ShockTube leblanc{"leblanc",
                          {1.0, 0.0, 0.0, (gamma - 1.0) * 0.1},
                          {1e-3, 0.0, 0.0, (gamma - 1.0) * 1e-10},
                          9.0,
                          3.0,
                          6.0,
                          gamma,
                          900,
                          6.6e-4};  // measured 5.08e-4 (mean over the 9-long tube) plus 30%
  check_tube(leblanc, true);
}
