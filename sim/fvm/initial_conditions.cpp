// See initial_conditions.hpp.
#include "fvm/initial_conditions.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "domain/symmetry.hpp"
#include "fvm/region_area.hpp"

namespace blast {
namespace {

struct Rect {
  double x0, x1, y0, y1;
};

enum class Coverage { outside, inside, cut };

bool contains(const Region& r, double x, double y) {
  switch (r.shape) {
    case RegionShape::half_plane:
      return (x - r.point[0]) * r.normal[0] + (y - r.point[1]) * r.normal[1] > 0.0;
    case RegionShape::box:
      return x > r.box[0] && x < r.box[1] && y > r.box[2] && y < r.box[3];
    case RegionShape::circle: {
      const double dx = x - r.center[0], dy = y - r.center[1];
      return dx * dx + dy * dy < r.radius * r.radius;
    }
  }
  return false;
}

/// Whether a cell lies wholly inside, wholly outside, or across the edge of a region (exact).
Coverage classify(const Region& r, const Rect& c) {
  switch (r.shape) {
    case RegionShape::half_plane: {
      int inside = 0;
      for (double x : {c.x0, c.x1}) {
        for (double y : {c.y0, c.y1}) {
          const double d = (x - r.point[0]) * r.normal[0] + (y - r.point[1]) * r.normal[1];
          if (d > 0.0) ++inside;
          if (d == 0.0) return Coverage::cut;  // edge through a corner: let sampling decide
        }
      }
      return inside == 4 ? Coverage::inside : inside == 0 ? Coverage::outside : Coverage::cut;
    }
    case RegionShape::box: {
      if (c.x1 <= r.box[0] || c.x0 >= r.box[1] || c.y1 <= r.box[2] || c.y0 >= r.box[3]) {
        return Coverage::outside;
      }
      if (c.x0 >= r.box[0] && c.x1 <= r.box[1] && c.y0 >= r.box[2] && c.y1 <= r.box[3]) {
        return Coverage::inside;
      }
      return Coverage::cut;
    }
    case RegionShape::circle: {
      const double nearest_x = std::clamp(r.center[0], c.x0, c.x1);
      const double nearest_y = std::clamp(r.center[1], c.y0, c.y1);
      const double near2 = std::pow(nearest_x - r.center[0], 2) + std::pow(nearest_y - r.center[1], 2);
      const double far_x = std::max(std::abs(c.x0 - r.center[0]), std::abs(c.x1 - r.center[0]));
      const double far_y = std::max(std::abs(c.y0 - r.center[1]), std::abs(c.y1 - r.center[1]));
      const double r2 = r.radius * r.radius;
      if (near2 >= r2) return Coverage::outside;
      if (far_x * far_x + far_y * far_y <= r2) return Coverage::inside;
      return Coverage::cut;
    }
  }
  return Coverage::cut;
}

/// The exact area of a circle's or a box's overlap with a cell; none for a half-plane.
std::optional<double> exact_overlap(const Region& r, const Rect& c) {
  switch (r.shape) {
    case RegionShape::circle:
      return circle_rectangle_area(r.center[0], r.center[1], r.radius, c.x0, c.x1, c.y0, c.y1);
    case RegionShape::box:
      return std::max(std::min(c.x1, r.box[1]) - std::max(c.x0, r.box[0]), 0.0) *
             std::max(std::min(c.y1, r.box[3]) - std::max(c.y0, r.box[2]), 0.0);
    case RegionShape::half_plane:
      return std::nullopt;
  }
  return std::nullopt;
}

Primitive ambient_state(const Scene& scene) {
  return {scene.ambient.density, scene.ambient.velocity_x, scene.ambient.velocity_y,
          scene.ambient.pressure};
}

}  // namespace

GridGeometry make_geometry(const Scene& scene) {
  const Domain d = simulated_domain(scene.domain);
  GridGeometry g;
  g.nx = d.cells_x();
  g.ny = d.cells_y();
  g.ghost_cells = scene.fvm.ghost_cells;
  g.x_min = d.x_min;
  g.y_min = d.y_min;
  // The full domain's cell size (a quadrant's extent over its cells could differ in the last bit).
  g.dx = (scene.domain.x_max - scene.domain.x_min) / scene.domain.cells_x();
  g.dy = (scene.domain.y_max - scene.domain.y_min) / scene.domain.cells_y();
  return g;
}

Primitive region_state(const Region& region, double gamma) {
  double pressure = region.state.pressure;
  if (region.energy && region.shape == RegionShape::circle) {
    // Internal energy per unit length E = p / (gamma - 1) * pi r^2.
    pressure = (gamma - 1.0) * *region.energy / (std::numbers::pi * region.radius * region.radius);
  }
  return {region.state.density, region.state.velocity_x, region.state.velocity_y, pressure};
}

SmallestInitialState smallest_initial_state(const Scene& scene) {
  const IdealGas gas{scene.gamma};
  SmallestInitialState smallest{scene.ambient.density, scene.ambient.pressure,
                                gas.sound_speed(scene.ambient.density, scene.ambient.pressure)};
  for (const Region& region : scene.regions) {
    const Primitive q = region_state(region, scene.gamma);
    smallest.density = std::min(smallest.density, q.density);
    smallest.pressure = std::min(smallest.pressure, q.pressure);
    smallest.sound_speed = std::min(smallest.sound_speed, gas.sound_speed(q.density, q.pressure));
  }
  return smallest;
}

/// Index of the last region containing the point, -1 for the ambient gas.
int containing_region(const Scene& scene, double x, double y) {
  for (int r = static_cast<int>(scene.regions.size()) - 1; r >= 0; --r) {
    if (contains(scene.regions[static_cast<std::size_t>(r)], x, y)) return r;
  }
  return -1;
}

Primitive state_at(const Scene& scene, double x, double y) {
  const int r = containing_region(scene, x, y);
  return r < 0 ? ambient_state(scene) : region_state(scene.regions[static_cast<std::size_t>(r)], scene.gamma);
}

namespace {

/// Fraction of a cell covered by each state: index 0 the ambient gas, r + 1 region r. A region
/// wholly covering the cell takes it from everything below. A cell cut by the edge of one circle
/// or box above that takes the exact area of the overlap (fvm/region_area.hpp); cells cut by
/// several edges, or by a half-plane, are sub-sampled. Samples are counted, so the result does not
/// depend on the order in which they are visited: a transposed or mirrored scene gives
/// bit-identical cells.
std::vector<double> cell_fractions(const Scene& scene, const Rect& cell) {
  std::vector<double> fractions(scene.regions.size() + 1, 0.0);
  int samples = 0;
  int cuts = 0;
  std::size_t cut_region = 0;
  std::size_t uniform = 0;
  for (std::size_t r = 0; r < scene.regions.size(); ++r) {
    const Coverage coverage = classify(scene.regions[r], cell);
    if (coverage == Coverage::inside) {
      uniform = r + 1;
      samples = 0;
      cuts = 0;
    } else if (coverage == Coverage::cut) {
      samples = std::max(samples, scene.regions[r].subsamples);
      ++cuts;
      cut_region = r;
    }
  }
  if (samples == 0) {
    fractions[uniform] = 1.0;
    return fractions;
  }
  const double width = cell.x1 - cell.x0, height = cell.y1 - cell.y0;
  if (cuts == 1) {
    if (const auto area = exact_overlap(scene.regions[cut_region], cell)) {
      const double fraction = std::clamp(*area / (width * height), 0.0, 1.0);
      fractions[cut_region + 1] = fraction;
      fractions[uniform] += 1.0 - fraction;
      return fractions;
    }
  }
  std::vector<int> counts(fractions.size(), 0);
  for (int b = 0; b < samples; ++b) {
    for (int a = 0; a < samples; ++a) {
      const double x = cell.x0 + (a + 0.5) * width / samples;
      const double y = cell.y0 + (b + 0.5) * height / samples;
      ++counts[static_cast<std::size_t>(containing_region(scene, x, y) + 1)];
    }
  }
  const double total = static_cast<double>(samples) * samples;
  for (std::size_t r = 0; r < counts.size(); ++r) fractions[r] = counts[r] / total;
  return fractions;
}

Rect cell_rect(const GridGeometry& g, int i, int j) {
  return {g.x_min + i * g.dx, g.x_min + (i + 1) * g.dx, g.y_min + j * g.dy,
          g.y_min + (j + 1) * g.dy};
}

}  // namespace

void set_initial_conditions(const Scene& scene, const GridGeometry& g, ConservedFields& fields) {
  const IdealGas gas{scene.gamma};
  const std::size_t states = scene.regions.size() + 1;

  // 1. The area each region actually covers on this grid, so that a region given by its energy
  //    deposits exactly that energy (not the energy of the ideal circle).
  std::vector<double> covered(states, 0.0);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::vector<double> f = cell_fractions(scene, cell_rect(g, i, j));
      for (std::size_t r = 0; r < states; ++r) covered[r] += f[r] * g.cell_area();
    }
  }
  // On a quadrant (domain/symmetry.hpp) a region covers a quarter of its area in the full
  // domain; its energy is the full domain's, so that the quadrant's cells are the full domain's.
  for (double& area : covered) area *= symmetry_copies(scene.domain);

  // 2. The conserved state of the ambient gas and of each region.
  std::vector<Conserved> state(states);
  state[0] = gas.to_conserved(ambient_state(scene));
  for (std::size_t r = 1; r < states; ++r) {
    const Region& region = scene.regions[r - 1];
    Primitive q = region_state(region, scene.gamma);
    if (region.energy && covered[r] > 0.0) q.pressure = (scene.gamma - 1.0) * *region.energy / covered[r];
    state[r] = gas.to_conserved(q);
  }

  // 3. Each cell: the mix of the states covering it, weighted by area.
#pragma omp parallel for schedule(dynamic, 4)
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::vector<double> f = cell_fractions(scene, cell_rect(g, i, j));
      Conserved u{};
      for (std::size_t r = 0; r < states; ++r) {
        if (f[r] == 0.0) continue;
        u.density += f[r] * state[r].density;
        u.momentum_x += f[r] * state[r].momentum_x;
        u.momentum_y += f[r] * state[r].momentum_y;
        u.energy += f[r] * state[r].energy;
      }
      const std::size_t k = g.index(i, j);
      fields.density[k] = u.density;
      fields.momentum_x[k] = u.momentum_x;
      fields.momentum_y[k] = u.momentum_y;
      fields.energy[k] = u.energy;
    }
  }
}

}  // namespace blast
