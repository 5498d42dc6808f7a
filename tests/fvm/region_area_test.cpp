// The exact circle-in-rectangle area (fvm/region_area.hpp) and the charge energy it gives.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "fvm/initial_conditions.hpp"
#include "fvm/region_area.hpp"
#include "scene/scene.hpp"

using blast::circle_rectangle_area;

namespace {

/// Brute force: the fraction of n x n sample points of the rectangle inside the circle, times
/// its area (error ~ perimeter / n).
double sampled_area(double cx, double cy, double r, double x0, double x1, double y0, double y1,
                    int n) {
  long inside = 0;
  for (int b = 0; b < n; ++b) {
    for (int a = 0; a < n; ++a) {
      const double x = x0 + (a + 0.5) * (x1 - x0) / n - cx;
      const double y = y0 + (b + 0.5) * (y1 - y0) / n - cy;
      if (x * x + y * y < r * r) ++inside;
    }
  }
  return (x1 - x0) * (y1 - y0) * static_cast<double>(inside) / (static_cast<double>(n) * n);
}

}  // namespace

TEST_CASE("circle area in a rectangle: whole, none, half, quarter", "[initial][area]") {
  const double pi = std::numbers::pi;
  CHECK(circle_rectangle_area(0.0, 0.0, 1.0, -2.0, 2.0, -2.0, 2.0) == Approx(pi).epsilon(1e-15));
  CHECK(circle_rectangle_area(0.0, 0.0, 1.0, 1.0, 2.0, -2.0, 2.0) == 0.0);
  CHECK(circle_rectangle_area(0.0, 0.0, 1.0, 0.0, 2.0, -2.0, 2.0) ==
        Approx(pi / 2).epsilon(1e-15));
  CHECK(circle_rectangle_area(3.0, -1.0, 2.0, 3.0, 9.0, -1.0, 5.0) ==
        Approx(pi).epsilon(1e-15));  // a quarter of r = 2
  // A square inside the circle is its own area.
  CHECK(circle_rectangle_area(0.0, 0.0, 1.0, -0.5, 0.5, -0.5, 0.5) == 1.0);
}

TEST_CASE("circle area agrees with fine sampling on random rectangles", "[initial][area]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> corner(-1.5, 1.5), side(0.01, 1.5);
  for (int n = 0; n < 200; ++n) {
    const double x0 = corner(rng), y0 = corner(rng), x1 = x0 + side(rng), y1 = y0 + side(rng);
    const double exact = circle_rectangle_area(0.1, -0.2, 1.0, x0, x1, y0, y1);
    const double sampled = sampled_area(0.1, -0.2, 1.0, x0, x1, y0, y1, 2000);
    // Sampling at 2000^2 points errs by about (perimeter in the box) / 2000 * spacing.
    CHECK(exact == Approx(sampled).margin(2e-3 * (x1 - x0) * (y1 - y0) + 1e-6));
  }
}

TEST_CASE("circle area: the cells of any grid add up to pi r^2, mirror images bit-identical",
          "[initial][area]") {
  // The paper's 1 kt charge (r = 0.288 m) on the hybrid's 80 cm cells and the 20 cm ones, and a
  // charge off the grid's symmetry points.
  for (const double cell : {0.8, 0.2, 0.07}) {
    for (const double offset : {0.0, 0.5 * cell, 0.013}) {
      double total = 0.0;
      for (int j = -8; j < 8; ++j) {
        for (int i = -8; i < 8; ++i) {
          const double x0 = offset + i * cell, y0 = offset + j * cell;
          const double area = circle_rectangle_area(0.0, 0.0, 0.288, x0, x0 + cell, y0, y0 + cell);
          total += area;
          // The transposed cell and the cell mirrored about the centre: the same bits.
          CHECK(circle_rectangle_area(0.0, 0.0, 0.288, y0, y0 + cell, x0, x0 + cell) == area);
          CHECK(circle_rectangle_area(0.0, 0.0, 0.288, -x0 - cell, -x0, -y0 - cell, -y0) == area);
        }
      }
      CHECK(total == Approx(std::numbers::pi * 0.288 * 0.288).epsilon(1e-13));
    }
  }
}

TEST_CASE("a charge smaller than one cell holds exactly its energy p / (gamma - 1) pi r^2",
          "[initial][area]") {
  // The 1 kt hybrid's layout (Table 1): 80 cm cells, r = 0.288 m. Before the exact area, 8 x 8
  // samples put 0.24 m^2 of charge in its cell instead of 0.2606 m^2 (-7.9 % of the energy).
  blast::Scene scene;
  scene.domain.x_min = scene.domain.y_min = -4.0;
  scene.domain.x_max = scene.domain.y_max = 4.0;
  scene.domain.cell_size = 0.8;
  scene.gamma = 1.4;
  scene.ambient = {1.225, 0.0, 0.0, 102000.0};
  blast::Region charge;
  charge.shape = blast::RegionShape::circle;
  charge.center = {0.0, 0.0};
  charge.radius = 0.288;
  charge.state = {1000.0, 0.0, 0.0, 2.11e13};
  scene.regions.push_back(charge);
  const blast::GridGeometry g = blast::make_geometry(scene);
  blast::ConservedFields fields;
  fields.resize(g.size());
  blast::set_initial_conditions(scene, g, fields);
  double mass = 0.0, energy = 0.0;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      mass += fields.density[g.index(i, j)] * g.cell_area();
      energy += fields.energy[g.index(i, j)] * g.cell_area();
    }
  }
  const double charge_area = std::numbers::pi * 0.288 * 0.288;
  const double box_area = 64.0;
  CHECK(energy == Approx(2.11e13 / 0.4 * charge_area + 102000.0 / 0.4 * (box_area - charge_area))
                      .epsilon(1e-13));
  CHECK(mass == Approx(1000.0 * charge_area + 1.225 * (box_area - charge_area)).epsilon(1e-13));
}
