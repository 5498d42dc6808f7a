// Sod's shock tube with GSPH against the exact solution, and against PySPH's GSPH.
#include <catch2/catch.hpp>
#include <iostream>

#include "reference/riemann_reference.hpp"
#include "sph/particle_probes.hpp"
#include "sph_test_util.hpp"

using namespace blast;

namespace {

/// L1 density error at t = 0.15 of a tube of unit length with `particles` lattice spacings.
double sod_l1(int particles, RiemannSolverKind riemann = RiemannSolverKind::exact) {
  Scene scene = testing::tube_scene(-0.5, 0.5, 0.0, 1.0 / particles, {1.0, 0.0, 0.0, 1.0},
                                    {0.125, 0.0, 0.0, 0.1}, 0.15);
  scene.sph.riemann = riemann;
  SphSimulation simulation(scene);
  const RunSummary summary = testing::run_to_end(scene, simulation);
  REQUIRE(summary.outcome.completed);
  const RiemannReference exact(scene);
  return sph::density_l1_error(
      *simulation.particles(),
      [&](double x, double y) { return exact.at(x, y, summary.time).density; }, -0.5, 0.5);
}

}  // namespace

TEST_CASE("Sod: L1 density error no worse than PySPH's GSPH, and converging", "[sph][sod]") {
  // PySPH 1.0b1 (Debian python3-pysph), its 1D example, t = 0.15, L1 = sum_i (m_i / rho_i)
  // |rho_i - rho_exact(x_i)| over [-0.5, 0.5] (script: sum over the last output file):
  //   /usr/bin/python3 /usr/lib/python3/dist-packages/pysph/examples/gas_dynamics/sod_shocktube.py
  //       --scheme gsph [--nl N] [--no-hybrid --monotonicity 2 --g1 0.25 --g2 0.5]
  //   example settings (I02, g1 0.2, g2 0.4, hybrid blending):  nl 320: 7.56e-3, 640: 4.71e-3,
  //                                                              1280: 2.98e-3
  //   the paper's settings (IwIn, g1 0.25, g2 0.5, no hybrid):  nl 320: 5.60e-3, 640: 3.27e-3,
  //                                                              1280: 1.98e-3
  // nl is the number of equal-mass particles on the left; the right has nl / 8, so nl 320 is 360
  // particles over the unit tube (spacing 1/640 left, 1/80 right). Our lattice has one spacing;
  // we compare at fewer particles than PySPH's: 320 against its 360, 640 against its 720.
  const double l1_160 = sod_l1(160), l1_320 = sod_l1(320), l1_640 = sod_l1(640);
  std::cout << "SPH Sod L1 density error (t = 0.15): 160 " << l1_160 << ", 320 " << l1_320
            << ", 640 " << l1_640 << "\n";
  // Measured here: 8.25e-3, 4.76e-3, 2.74e-3 (order about 0.8, as PySPH's 0.65-0.8).
  CHECK(l1_320 < 5.60e-3);
  CHECK(l1_640 < 3.27e-3);
  CHECK(l1_640 < 0.8 * l1_320);
  CHECK(l1_320 < 0.8 * l1_160);
}

TEST_CASE("Sod with HLLC pairs is close to the exact-solver result", "[sph][sod]") {
  // PySPH measured 3.13e-3 with HLLC at 720 particles (gsph-scheme-notes.md).
  const double l1 = sod_l1(320, RiemannSolverKind::hllc);
  std::cout << "SPH Sod L1 density error with HLLC, 320: " << l1 << "\n";
  CHECK(l1 < 5.60e-3);
}
