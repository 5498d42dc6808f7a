// See initial_conditions.hpp.
#include "fvm/initial_conditions.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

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

Primitive ambient_state(const Scene& scene) {
  return {scene.ambient.density, scene.ambient.velocity_x, scene.ambient.velocity_y,
          scene.ambient.pressure};
}

}  // namespace

GridGeometry make_geometry(const Scene& scene) {
  GridGeometry g;
  g.nx = scene.domain.cells_x();
  g.ny = scene.domain.cells_y();
  g.ghost_cells = scene.fvm.ghost_cells;
  g.x_min = scene.domain.x_min;
  g.y_min = scene.domain.y_min;
  g.dx = (scene.domain.x_max - scene.domain.x_min) / g.nx;
  g.dy = (scene.domain.y_max - scene.domain.y_min) / g.ny;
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

Primitive state_at(const Scene& scene, double x, double y) {
  for (auto r = scene.regions.rbegin(); r != scene.regions.rend(); ++r) {
    if (contains(*r, x, y)) return region_state(*r, scene.gamma);
  }
  return ambient_state(scene);
}

void set_initial_conditions(const Scene& scene, const GridGeometry& g, ConservedFields& fields) {
  const IdealGas gas{scene.gamma};
#pragma omp parallel for schedule(dynamic, 4)
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const Rect cell{g.x_min + i * g.dx, g.x_min + (i + 1) * g.dx, g.y_min + j * g.dy,
                      g.y_min + (j + 1) * g.dy};
      // The topmost region that covers the whole cell decides it, unless a region above it cuts
      // the cell, in which case the cell is sub-sampled.
      int samples = 0;
      Primitive uniform = ambient_state(scene);
      for (const Region& r : scene.regions) {
        const Coverage coverage = classify(r, cell);
        if (coverage == Coverage::inside) {
          uniform = region_state(r, scene.gamma);
          samples = 0;
        } else if (coverage == Coverage::cut) {
          samples = std::max(samples, r.subsamples);
        }
      }
      Conserved u{};
      if (samples == 0) {
        u = gas.to_conserved(uniform);
      } else {
        for (int b = 0; b < samples; ++b) {
          for (int a = 0; a < samples; ++a) {
            const double x = cell.x0 + (a + 0.5) * g.dx / samples;
            const double y = cell.y0 + (b + 0.5) * g.dy / samples;
            const Conserved s = gas.to_conserved(state_at(scene, x, y));
            u.density += s.density;
            u.momentum_x += s.momentum_x;
            u.momentum_y += s.momentum_y;
            u.energy += s.energy;
          }
        }
        const double inv = 1.0 / (samples * samples);
        u = {u.density * inv, u.momentum_x * inv, u.momentum_y * inv, u.energy * inv};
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
