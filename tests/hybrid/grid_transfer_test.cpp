// FVM <-> particle transfers of the hybrid coupling: Eq. 23 and the two deposit modes.
#include "hybrid/grid_transfer.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>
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

namespace {

/// A lattice of spacing (spacing_x, spacing_y) over the grid, from the low corner, at density
/// rho and at rest, with h = 1.5 sqrt(spacing_x spacing_y) (the kernel factor of the paper).
struct Lattice {
  std::vector<double> x, y, vx, vy, rho, p, m, e, h;
  [[nodiscard]] DepositingParticles view() const {
    return {x.size(),   x.data(), y.data(), vx.data(), vy.data(),
            rho.data(), p.data(), m.data(), e.data(),  h.data()};
  }
};

Lattice lattice(const GridGeometry& g, double spacing_x, double spacing_y, double density) {
  Lattice l;
  const int columns = static_cast<int>(std::lround(g.nx * g.dx / spacing_x));
  const int rows = static_cast<int>(std::lround(g.ny * g.dy / spacing_y));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      l.x.push_back(g.x_min + (c + 0.5) * spacing_x),
          l.y.push_back(g.y_min + (r + 0.5) * spacing_y);
      l.vx.push_back(0.0), l.vy.push_back(0.0), l.rho.push_back(density), l.p.push_back(1.0);
      l.m.push_back(density * spacing_x * spacing_y), l.e.push_back(2.5);
      l.h.push_back(1.5 * std::sqrt(spacing_x * spacing_y));
    }
  }
  return l;
}

double largest_mass_deviation(const Deposit& d, double density) {
  double worst = 0.0;
  for (double mass : d.mass) worst = std::max(worst, std::abs(mass / density - 1.0));
  return worst;
}

}  // namespace

// A rarefied lattice, 1.74 columns per cell (Toro's test 1 laid its plateau at 0.0117 for cells
// of 0.02): the tent weights alias (each cell's share depends on where the columns fall), the
// kernel weights give the density back. Measured: tent 5.7e-2, kernel 1.5e-5 (largest relative
// deviation of a cell's mass).
TEST_CASE("kernel deposit weights give a sparse lattice's density back where the tent aliases",
          "[hybrid]") {
  const GridGeometry g = grid(23, 4);  // 23 cells: 40 columns of 2.3 lattice spacings
  const double spacing = g.dx / 4.0, density = 0.43;
  const Lattice l = lattice(g, 2.3 * spacing, spacing, density);
  GridSides periodic;
  periodic.periodic_x = periodic.periodic_y = true;
  const double tent = largest_mass_deviation(deposit_particles(g, l.view(), periodic), density);
  DepositKernel kernel{true, 2.0 * g.dx / 3.0};  // the cap of a two-cell boundary ring
  const double smooth =
      largest_mass_deviation(deposit_particles(g, l.view(), periodic, kernel), density);
  std::cout << "sparse lattice, largest cell mass deviation: tent " << tent << ", kernel " << smooth
            << "\n";
  CHECK(tent > 1e-2);
  CHECK(smooth < 1e-4);
}

// The kernel weights of a full lattice (4 x 4 per cell, h = 1.5 spacings, reaching a cell and an
// eighth): uniform cells at outflow and periodic sides (a whole number of lattice periods per
// cell: the Gaussian's aliasing integrates out) and the totals to round-off. At reflecting sides
// the shares that fall across a wall come back as the mirror particles' would: the same cells as
// a deposit of the lattice and its mirror image (normal velocity reversed) on a grid two cells
// wider on each side.
TEST_CASE("kernel deposit weights: a full lattice is uniform, totals kept, walls mirrored",
          "[hybrid]") {
  const GridGeometry g = grid(6, 5);
  const double spacing = g.dx / 4.0, density = 1.3, velocity = 0.2;
  Lattice l = lattice(g, spacing, spacing, density);
  for (double& v : l.vx) v = velocity;
  const DepositKernel kernel{true, 2.0 * g.dx / 3.0};
  for (int periodic = 0; periodic < 2; ++periodic) {
    GridSides sides;  // outflow: shares beyond a side are folded back onto the edge cell
    sides.periodic_x = sides.periodic_y = periodic == 1;
    const Deposit d = deposit_particles(g, l.view(), sides, kernel);
    INFO("periodic " << periodic);
    double mass = 0.0, momentum = 0.0;
    for (std::size_t c = 0; c < d.mass.size(); ++c) {
      mass += d.mass[c] * g.cell_area(), momentum += d.momentum_x[c] * g.cell_area();
    }
    const double total = density * g.nx * g.ny * g.cell_area();
    CHECK(mass == Approx(total).epsilon(1e-14));
    CHECK(momentum == Approx(total * velocity).epsilon(1e-14));
    CHECK(largest_mass_deviation(d, density) < 1e-13);
  }
  // Wider kernels for the walls (h = 0.6 cells, reaching 1.8): shares that cross a wall by more
  // than a cell must land in the second cell from it, not the first.
  for (double& h : l.h) h = 0.6 * g.dx;
  GridSides walls;
  walls.reflect_x_low = walls.reflect_x_high = true;
  walls.periodic_y = true;
  const Deposit d = deposit_particles(g, l.view(), walls, kernel);
  GridGeometry wide = g;
  wide.nx = g.nx + 4;
  wide.x_min = g.x_min - 2.0 * g.dx;
  Lattice mirrored = lattice(wide, spacing, spacing, density);
  const double x_max = g.x_min + g.nx * g.dx;
  for (std::size_t n = 0; n < mirrored.x.size(); ++n) {
    const bool inside = mirrored.x[n] > g.x_min && mirrored.x[n] < x_max;
    mirrored.vx[n] = inside ? velocity : -velocity;
    mirrored.h[n] = 0.6 * g.dx;
  }
  GridSides wide_sides;
  wide_sides.periodic_y = true;
  const Deposit w = deposit_particles(wide, mirrored.view(), wide_sides, kernel);
  double edge_momentum = 0.0;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * g.nx + i;
      const std::size_t cw = static_cast<std::size_t>(j) * wide.nx + (i + 2);
      REQUIRE(d.mass[c] == Approx(w.mass[cw]).epsilon(1e-12));
      REQUIRE(d.momentum_x[c] == Approx(w.momentum_x[cw]).epsilon(1e-12).margin(1e-15));
      if (i == 0) edge_momentum += d.momentum_x[c];
    }
  }
  // The walls took something off: the edge cells hold less than the lattice's own momentum.
  CHECK(edge_momentum < 0.99 * density * velocity * g.ny);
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
