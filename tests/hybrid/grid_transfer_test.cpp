// FVM <-> particle transfers of the hybrid coupling: Eq. 23 and the two deposit modes.
#include "hybrid/grid_transfer.hpp"

#include <catch2/catch.hpp>
#include <random>

#include "hybrid/injection_map.hpp"

using namespace blast;
using namespace blast::hybrid;

namespace {

GridGeometry grid(int nx, int ny) {
  GridGeometry g;
  g.nx = nx;
  g.ny = ny;
  g.ghost_cells = 4;
  g.x_min = -1.0;
  g.y_min = 0.5;
  g.dx = 0.25;
  g.dy = 0.25;
  return g;
}

}  // namespace

TEST_CASE("bilinear interpolation (Eq. 23) reproduces any linear field exactly", "[hybrid]") {
  const GridGeometry g = grid(12, 9);
  CellField f(g.size());
  auto linear = [](double x, double y) { return 3.0 - 2.0 * x + 0.75 * y; };
  for (int j = -g.ghost_cells; j < g.ny + g.ghost_cells; ++j) {
    for (int i = -g.ghost_cells; i < g.nx + g.ghost_cells; ++i) {
      f[g.index(i, j)] = linear(g.x_center(i), g.y_center(j));
    }
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(g.x_min, g.x_min + g.nx * g.dx),
      uy(g.y_min, g.y_min + g.ny * g.dy);
  for (int n = 0; n < 2000; ++n) {
    const double x = ux(rng), y = uy(rng);
    REQUIRE(interpolate(g, f, x, y) == Approx(linear(x, y)).margin(1e-13));
  }
  // At a cell centre it returns the cell value.
  CHECK(interpolate(g, f, g.x_center(3), g.y_center(5)) == Approx(f[g.index(3, 5)]));
}

TEST_CASE("weights of a point sum to one and pick the four nearest centres", "[hybrid]") {
  const GridGeometry g = grid(8, 8);
  const Stencil s = bilinear_stencil(g, g.x_center(2) + 0.1 * g.dx, g.y_center(4) - 0.3 * g.dy);
  CHECK(s.i == 2);
  CHECK(s.j == 3);
  CHECK(s.weight[0] + s.weight[1] + s.weight[2] + s.weight[3] == Approx(1.0));
  CHECK(s.weight[2] == Approx(0.9 * 0.7));  // (2, 4): 0.1 dx away in x, 0.3 dy away in y
}

TEST_CASE("depositing a uniform particle lattice gives the uniform field back", "[hybrid]") {
  const GridGeometry g = grid(6, 5);
  const int beta = 4;
  const double density = 1.7, velocity_x = 0.3, velocity_y = -0.4, pressure = 2.5;
  const double gamma = 1.4, e = pressure / ((gamma - 1.0) * density);
  std::vector<double> x, y, vx, vy, rho, p, m, ie;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      for (const auto& site : cell_sites(g, i, j, beta)) {
        x.push_back(site[0]);
        y.push_back(site[1]);
        vx.push_back(velocity_x);
        vy.push_back(velocity_y);
        rho.push_back(density);
        p.push_back(pressure);
        m.push_back(density * g.cell_area() / (beta * beta));
        ie.push_back(e);
      }
    }
  }
  const DepositingParticles particles{x.size(),   x.data(), y.data(), vx.data(), vy.data(),
                                      rho.data(), p.data(), m.data(), ie.data()};
  const Deposit d = deposit_particles(g, particles);
  double total_mass = 0.0, deposited_mass = 0.0, total_energy = 0.0, deposited_energy = 0.0;
  for (std::size_t n = 0; n < x.size(); ++n) {
    total_mass += m[n];
    total_energy += m[n] * (e + 0.5 * (velocity_x * velocity_x + velocity_y * velocity_y));
  }
  for (std::size_t c = 0; c < d.weight.size(); ++c) {
    // Conservative mode: every cell, edge cells included (ghost weights fold back).
    REQUIRE(d.mass[c] == Approx(density).epsilon(1e-13));
    REQUIRE(d.momentum_x[c] == Approx(density * velocity_x).epsilon(1e-13));
    REQUIRE(d.momentum_y[c] == Approx(density * velocity_y).epsilon(1e-13));
    // Primitive average (Eq. 24).
    REQUIRE(d.density[c] / d.weight[c] == Approx(density).epsilon(1e-13));
    REQUIRE(d.pressure[c] / d.weight[c] == Approx(pressure).epsilon(1e-13));
    deposited_mass += d.mass[c] * g.cell_area();
    deposited_energy += d.energy[c] * g.cell_area();
  }
  CHECK(deposited_mass == Approx(total_mass).epsilon(1e-14));
  CHECK(deposited_energy == Approx(total_energy).epsilon(1e-14));
}

TEST_CASE("deposited totals equal the particles' totals for any particle positions", "[hybrid]") {
  const GridGeometry g = grid(10, 10);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(g.x_min, g.x_min + g.nx * g.dx),
      uy(g.y_min, g.y_min + g.ny * g.dy), value(0.1, 2.0), velocity(-1.0, 1.0);
  const std::size_t n = 5000;
  std::vector<double> x(n), y(n), vx(n), vy(n), rho(n), p(n), m(n), ie(n);
  double mass = 0.0, momentum_x = 0.0, energy = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = ux(rng), y[k] = uy(rng), vx[k] = velocity(rng), vy[k] = velocity(rng);
    rho[k] = value(rng), p[k] = value(rng), m[k] = value(rng), ie[k] = value(rng);
    mass += m[k];
    momentum_x += m[k] * vx[k];
    energy += m[k] * (ie[k] + 0.5 * (vx[k] * vx[k] + vy[k] * vy[k]));
  }
  const Deposit d = deposit_particles(
      g, {n, x.data(), y.data(), vx.data(), vy.data(), rho.data(), p.data(), m.data(), ie.data()});
  double dm = 0.0, dmx = 0.0, de = 0.0;
  for (std::size_t c = 0; c < d.mass.size(); ++c) {
    dm += d.mass[c] * g.cell_area();
    dmx += d.momentum_x[c] * g.cell_area();
    de += d.energy[c] * g.cell_area();
  }
  CHECK(dm == Approx(mass).epsilon(1e-13));
  CHECK(dmx == Approx(momentum_x).epsilon(1e-12));
  CHECK(de == Approx(energy).epsilon(1e-13));
}

TEST_CASE("injection sites continue the particle lattice", "[hybrid]") {
  const GridGeometry g = grid(5, 5);
  const int beta = 4;
  const double spacing = g.dx / beta;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const auto sites = cell_sites(g, i, j, beta);
      REQUIRE(sites.size() == 16);
      for (const auto& s : sites) {
        // x = x_min + (k + 1/2) spacing for a whole k: the global lattice of the initial particles.
        const double kx = (s[0] - g.x_min) / spacing - 0.5, ky = (s[1] - g.y_min) / spacing - 0.5;
        REQUIRE(std::abs(kx - std::round(kx)) < 1e-9);
        REQUIRE(std::abs(ky - std::round(ky)) < 1e-9);
        REQUIRE(containing_cell(g, s[0], s[1]) == static_cast<long>(j) * g.nx + i);
      }
    }
  }
  CHECK(containing_cell(g, g.x_min - 1e-9, g.y_min + 0.1) == -1);
}
