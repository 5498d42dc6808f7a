// A smooth density wave advected diagonally through a periodic box: the exact solution is the
// initial one translated by (u t, v t), and a second-order scheme must converge at order ~2.
#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <numbers>

#include "scene_builders.hpp"

using namespace blast;

namespace {

constexpr double kAmplitude = 0.2;
constexpr double kPi = std::numbers::pi;

/// Exact cell average of 1 + A sin(2 pi (x + y)) over the square cell of side h centred at
/// (x, y): the sine's average over [x - h/2, x + h/2] is sin(.) * sin(pi h) / (pi h), per axis.
double mean_density(double x, double y, double h) {
  const double sinc = std::sin(kPi * h) / (kPi * h);
  return 1.0 + kAmplitude * std::sin(2.0 * kPi * (x + y)) * sinc * sinc;
}

double wave_l1_error(int cells, SlopeLimiter limiter) {
  Scene scene;
  scene.name = "smooth-wave";
  scene.domain.cell_size = 1.0 / cells;
  scene.domain.boundary = {BoundaryKind::periodic, BoundaryKind::periodic,
                           BoundaryKind::periodic, BoundaryKind::periodic};
  scene.ambient = {1.0, 1.0, 1.0, 1.0};
  scene.fvm.limiter = limiter;
  // Half a period along each axis moves the phase x + y by one whole period: the wave is back
  // where it started.
  scene.time.end_time = 0.5;
  FvmSimulation simulation(scene);
  const GridGeometry& g = simulation.solver().geometry();
  ConservedFields& u = simulation.solver().conserved();
  const double velocity = 1.0, pressure = 1.0, gamma = scene.gamma;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const auto k = g.index(i, j);
      const double rho = mean_density(g.x_center(i), g.y_center(j), g.dx);
      u.density[k] = rho;
      u.momentum_x[k] = rho * velocity;
      u.momentum_y[k] = rho * velocity;
      u.energy[k] = pressure / (gamma - 1.0) + rho * velocity * velocity;  // rho |u|^2 / 2, |u|^2 = 2
    }
  }
  const RunSummary summary = testing::run_to_end(scene, simulation);
  REQUIRE(summary.outcome.completed);
  double error = 0.0;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      error += std::abs(u.density[g.index(i, j)] - mean_density(g.x_center(i), g.y_center(j), g.dx));
    }
  }
  return error / (g.nx * g.ny);
}

}  // namespace

TEST_CASE("a smooth wave converges at second order", "[fvm][convergence]") {
  for (SlopeLimiter limiter : {SlopeLimiter::mc, SlopeLimiter::mc_fourth_order}) {
    const double e32 = wave_l1_error(32, limiter);
    const double e64 = wave_l1_error(64, limiter);
    const double e128 = wave_l1_error(128, limiter);
    const double order = std::log2(e64 / e128);
    std::cout << (limiter == SlopeLimiter::mc ? "MC" : "MC4") << " smooth wave L1: 32 " << e32
              << ", 64 " << e64 << ", 128 " << e128 << "; order " << std::log2(e32 / e64) << ", "
              << order << "\n";
    CHECK(order >= 1.8);
  }
}
