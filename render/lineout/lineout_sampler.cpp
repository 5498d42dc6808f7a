// See lineout_sampler.hpp.
#include "render/lineout/lineout_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "reference/riemann_reference.hpp"
#include "reference/sedov_taylor.hpp"
#include "render/field_values.hpp"
#include "render/view_window.hpp"

namespace blast::render {
namespace {

struct Segment {
  double x0, y0, dx, dy, length;
  explicit Segment(const Lineout& l)
      : x0(l.start[0]),
        y0(l.start[1]),
        dx(l.end[0] - l.start[0]),
        dy(l.end[1] - l.start[1]),
        length(std::hypot(dx, dy)) {}
  [[nodiscard]] double px(double s) const { return x0 + dx * s / length; }
  [[nodiscard]] double py(double s) const { return y0 + dy * s / length; }
};

bool cell_of(const GridGeometry& g, double x, double y, int& i, int& j) {
  const double fx = (x - g.x_min) / g.dx, fy = (y - g.y_min) / g.dy;
  if (fx < 0.0 || fy < 0.0 || fx > g.nx || fy > g.ny) return false;
  i = std::min(static_cast<int>(fx), g.nx - 1);  // x_max itself belongs to the last cell
  j = std::min(static_cast<int>(fy), g.ny - 1);
  return true;
}

int sample_count(const Lineout& l, const GridGeometry& g, double length) {
  if (l.samples >= 2) return l.samples;
  return std::clamp(static_cast<int>(std::ceil(2.0 * length / std::min(g.dx, g.dy))) + 1, 2,
                    100000);
}

/// The energy per unit length of the first circle region (the charge) and its centre.
bool blast_charge(const Scene& scene, double gamma, double& energy) {
  for (const Region& r : scene.regions) {
    if (r.shape != RegionShape::circle) continue;
    energy = r.energy ? *r.energy
                      : r.state.pressure / (gamma - 1.0) * std::numbers::pi * r.radius * r.radius;
    return true;
  }
  return false;
}

void add_sedov(const Lineout& l, const Scene& scene, const Segment& seg, double time,
               LineoutData& data) {
  double energy = 0.0;
  if (!(time > 0.0) || !blast_charge(scene, scene.gamma, energy)) return;
  double radius = 0.0;
  try {
    radius = sedov_taylor_radius(energy, scene.ambient.density, time, scene.gamma);
  } catch (const std::invalid_argument&) {
    return;  // no tabulated alpha for this gamma: no reference rather than a wrong one
  }
  const auto center = scene.probes.center.value_or(std::array<double, 2>{0.0, 0.0});
  // |start + u s - c| = R for the unit direction u: s^2 + 2 b s + c0 = 0.
  const double ux = seg.dx / seg.length, uy = seg.dy / seg.length;
  const double ox = l.start[0] - center[0], oy = l.start[1] - center[1];
  const double b = ox * ux + oy * uy, c0 = ox * ox + oy * oy - radius * radius;
  const double disc = b * b - c0;
  if (disc < 0.0) return;
  for (double s : {-b - std::sqrt(disc), -b + std::sqrt(disc)}) {
    if (s >= 0.0 && s <= seg.length) data.shock_crossings.push_back(s);
  }
  data.reference_label = "Sedov-Taylor shock radius";
}

}  // namespace

double lineout_outside_fraction(const Lineout& l, const GridGeometry& g) {
  const Segment seg(l);
  int outside = 0, i = 0, j = 0;
  constexpr int n = 1000;
  for (int k = 0; k <= n; ++k) {
    const double s = seg.length * k / n;
    if (!cell_of(g, seg.px(s), seg.py(s), i, j)) ++outside;
  }
  return outside / static_cast<double>(n + 1);
}

LineoutData sample_lineout(const Lineout& l, const Scene& scene, const GridView* grid,
                           const IdealGas& gas, const ParticleView* particles, double time) {
  const GridGeometry g = grid ? *grid->geometry : domain_geometry(scene.domain);
  const Segment seg(l);
  LineoutData data;
  data.length = seg.length;

  // The FVM profile.
  // Without a grid, the exact curve still needs a fine sampling.
  const int n = grid ? sample_count(l, g, seg.length) : (l.samples >= 2 ? l.samples : 400);
  for (int k = 0; k < n; ++k) {
    const double s = seg.length * k / (n - 1);
    const double x = seg.px(s), y = seg.py(s);
    int i = 0, j = 0;
    if (grid && cell_of(g, x, y, i, j)) {
      data.fvm.add(s, x, y, grid_cell_value(*grid, gas, l.field, i, j));
    }
  }

  // SPH particles within the distance of the segment.
  if (particles && particles->count > 0 && l.field != RenderField::schlieren) {
    const double reach = l.particle_distance.value_or(std::min(g.dx, g.dy));
    const double ux = seg.dx / seg.length, uy = seg.dy / seg.length;
    for (std::size_t k = 0; k < particles->count; ++k) {
      const double rx = particles->position_x[k] - l.start[0];
      const double ry = particles->position_y[k] - l.start[1];
      const double s = rx * ux + ry * uy;
      if (s < 0.0 || s > seg.length || std::abs(rx * uy - ry * ux) > reach) continue;
      data.sph.add(s, particles->position_x[k], particles->position_y[k],
                   particle_value(l.field, *particles, k));
    }
    // Sorted by distance, so that the CSV reads along the line.
    std::vector<std::size_t> order(data.sph.distance.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return data.sph.distance[a] < data.sph.distance[b];
    });
    LineoutSeries sorted{"sph", {}, {}, {}, {}};
    for (std::size_t k : order) {
      sorted.add(data.sph.distance[k], data.sph.x[k], data.sph.y[k], data.sph.value[k]);
    }
    data.sph = std::move(sorted);
  }

  // The reference.
  if (!l.reference || !(time > 0.0)) return data;
  if (scene.reference.kind == ReferenceKind::riemann && l.field != RenderField::schlieren) {
    const RiemannReference exact(scene);
    const int m = std::min(4 * n, 20000);
    for (int k = 0; k < m; ++k) {
      const double s = seg.length * k / (m - 1);
      const double x = seg.px(s), y = seg.py(s);
      int i = 0, j = 0;
      if (!cell_of(g, x, y, i, j)) continue;
      data.reference.add(s, x, y, primitive_value(l.field, exact.at(x, y, time), gas));
    }
    data.reference_label = "exact Riemann solution";
  } else if (scene.reference.kind == ReferenceKind::sedov) {
    add_sedov(l, scene, seg, time, data);
  }
  return data;
}

}  // namespace blast::render
