// Sod's shock tube with the hybrid, against the exact solution, against SPH alone at the same
// particle spacing and against the coarse FVM alone.
#include <catch2/catch.hpp>
#include <iostream>

#include "hybrid/hybrid_probes.hpp"
#include "hybrid_test_util.hpp"
#include "reference/riemann_reference.hpp"
#include "run/fvm_simulation.hpp"
#include "sph/particle_probes.hpp"

using namespace blast;

namespace {

const GasState kSodLeft{1.0, 0.0, 0.0, 1.0}, kSodRight{0.125, 0.0, 0.0, 0.1};
constexpr double kSpacing = 1.0 / 320.0;  // the SPH Sod test's middle resolution
constexpr double kEnd = 0.15;

struct HybridSod {
  double l1 = 0.0;
  /// Largest |rho - rho_exact| / rho_exact in the undisturbed gas 0.05 beyond the waves
  /// (x < head of the rarefaction - 0.05, x > shock + 0.05): where a wave sent out by the
  /// coupling boundary would show.
  double quiet_gas_deviation = 0.0;
  std::size_t peak_particles = 0;
};

HybridSod run_hybrid_sod(HybridDeposit deposit) {
  Scene scene = testing::hybrid_tube_scene(-0.5, 0.5, 0.0, kSpacing, 4, kSodLeft, kSodRight, kEnd);
  scene.hybrid.deposit = deposit;
  HybridSimulation simulation(scene);
  const RunSummary summary = testing::run_to_end(scene, simulation);
  REQUIRE(summary.outcome.completed);
  const RiemannReference exact(scene);
  const auto exact_density = [&](double x, double y) {
    return exact.at(x, y, summary.time).density;
  };
  HybridSod result;
  result.l1 = hybrid::density_l1_error(*simulation.grid(), *simulation.particles(), 4,
                                       exact_density, -0.5, 0.5);
  result.peak_particles = simulation.hybrid_counters().peak_particles;
  // Sod's waves at t: rarefaction head at -c_L t = -1.1832 t, shock at 1.7522 t.
  const double head = -1.18322 * summary.time - 0.05, shock = 1.75216 * summary.time + 0.05;
  const GridView grid = *simulation.grid();
  const GridGeometry& g = *grid.geometry;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const double x = g.x_center(i);
      if (x > head && x < shock) continue;
      const double rho = grid.conserved->density[g.index(i, j)];
      const double reference = exact_density(x, g.y_center(j));
      result.quiet_gas_deviation =
          std::max(result.quiet_gas_deviation, std::abs(rho - reference) / reference);
    }
  }
  const ParticleView p = *simulation.particles();
  for (std::size_t n = 0; n < p.count; ++n) {
    const double x = p.position_x[n];
    if (x > head && x < shock) continue;
    const double reference = exact_density(x, p.position_y[n]);
    result.quiet_gas_deviation =
        std::max(result.quiet_gas_deviation, std::abs(p.density[n] - reference) / reference);
  }
  return result;
}

double sph_sod_l1() {
  const Scene scene = testing::tube_scene(-0.5, 0.5, 0.0, kSpacing, kSodLeft, kSodRight, kEnd);
  SphSimulation simulation(scene);
  const RunSummary summary = testing::run_to_end(scene, simulation);
  REQUIRE(summary.outcome.completed);
  const RiemannReference exact(scene);
  return sph::density_l1_error(
      *simulation.particles(),
      [&](double x, double y) { return exact.at(x, y, summary.time).density; }, -0.5, 0.5);
}

/// The coarse FVM alone (80 cells), measured as the hybrid's FVM part is (on the lattice sites).
double coarse_fvm_sod_l1() {
  Scene scene = testing::hybrid_tube_scene(-0.5, 0.5, 0.0, kSpacing, 4, kSodLeft, kSodRight, kEnd);
  scene.method = Method::fvm;
  FvmSimulation simulation(scene);
  const RunSummary summary = testing::run_to_end(scene, simulation);
  REQUIRE(summary.outcome.completed);
  const RiemannReference exact(scene);
  GridView grid = *simulation.grid();
  const std::vector<std::int8_t> all_fvm(
      static_cast<std::size_t>(grid.geometry->nx) * grid.geometry->ny,
      static_cast<std::int8_t>(CellRegion::fvm_only));
  grid.region = &all_fvm;
  return hybrid::density_l1_error(
      grid, ParticleView{}, 4,
      [&](double x, double y) { return exact.at(x, y, summary.time).density; }, -0.5, 0.5);
}

}  // namespace

// Issue 4's accuracy requirement. Measured: hybrid 3.28e-3 (primitive-average deposit 3.35e-3),
// SPH alone 3.22e-3 (1.02x), coarse FVM alone 5.69e-3; 2,944 particles at most (3.47e-3 and
// 3.58e-3 while the boundary ring was laid anew on the lattice every step). Before the
// regions' gap fill worked in a strip periodic across (coupling_regions.hpp) the SPH region
// broke into patches with frozen rings between the rarefaction's tail and the contact, and the
// hybrid was 7.7e-3, worse than either method alone.
TEST_CASE("hybrid Sod: L1 within 15% of SPH alone at the same spacing, better than coarse FVM",
          "[hybrid][sod]") {
  const HybridSod hybrid = run_hybrid_sod(HybridDeposit::conservative);
  const HybridSod paper = run_hybrid_sod(HybridDeposit::primitive_average);
  const double sph = sph_sod_l1();
  const double fvm = coarse_fvm_sod_l1();
  std::cout << "Sod L1 density error, particles 1/320, coarse cells 1/80 (t = 0.15): hybrid "
            << hybrid.l1 << " (" << hybrid.peak_particles << " particles at most), hybrid with "
            << "the paper's primitive-average deposit " << paper.l1 << ", SPH alone " << sph
            << ", coarse FVM alone " << fvm << "\n";
  CHECK(hybrid.l1 <= 1.15 * sph);
  CHECK(hybrid.l1 < fvm);
  // SPH only where it is needed: fewer particles than SPH alone would use (5,120 here).
  CHECK(hybrid.peak_particles < 4000);
}

TEST_CASE("hybrid Sod: the waves cross the coupling boundary without sending out spurious waves",
          "[hybrid][sod]") {
  const HybridSod hybrid = run_hybrid_sod(HybridDeposit::conservative);
  std::cout << "hybrid Sod: largest relative density deviation in the undisturbed gas "
            << hybrid.quiet_gas_deviation << "\n";
  // Stated amplitude: 0.5 % of the local density, 1/200 of Sod's smallest jump (the shock's
  // 112 %). Measured 5.3e-4 (1.4e-3 while the ring was laid anew on the lattice every step:
  // the quiet gas next to it, where SPH's summation density met the fresh lattice).
  CHECK(hybrid.quiet_gas_deviation < 5e-3);
}
