// See grid_transfer.hpp.
#include "hybrid/grid_transfer.hpp"

#include <algorithm>
#include <cmath>

namespace blast::hybrid {

Stencil bilinear_stencil(const GridGeometry& g, double x, double y) {
  // Position in units of cells, measured from the centre of cell (0, 0).
  const double fx = (x - g.x_min) / g.dx - 0.5;
  const double fy = (y - g.y_min) / g.dy - 0.5;
  Stencil s;
  s.i = static_cast<int>(std::floor(fx));
  s.j = static_cast<int>(std::floor(fy));
  const double tx = fx - s.i, ty = fy - s.j;
  s.weight = {(1.0 - tx) * (1.0 - ty), tx * (1.0 - ty), (1.0 - tx) * ty, tx * ty};
  return s;
}

double interpolate(const GridGeometry& g, const CellField& f, double x, double y) {
  const Stencil s = bilinear_stencil(g, x, y);
  const std::size_t k = g.index(s.i, s.j);
  const std::size_t up = static_cast<std::size_t>(g.stride());
  return s.weight[0] * f[k] + s.weight[1] * f[k + 1] + s.weight[2] * f[k + up] +
         s.weight[3] * f[k + up + 1];
}

Primitive interpolate_primitive(const GridGeometry& g, const PrimitiveFields& q, double x,
                                double y) {
  return {interpolate(g, q.density, x, y), interpolate(g, q.velocity_x, x, y),
          interpolate(g, q.velocity_y, x, y), interpolate(g, q.pressure, x, y)};
}

namespace {

/// The interior index a stencil index lands on: wrapped across a periodic axis, folded back onto
/// the edge cell otherwise.
int interior_index(int index, int count, bool periodic) {
  if (periodic) return (index % count + count) % count;
  return std::clamp(index, 0, count - 1);
}

}  // namespace

Deposit deposit_particles(const GridGeometry& g, const DepositingParticles& p, GridSides sides) {
  const std::size_t cells = static_cast<std::size_t>(g.nx) * g.ny;
  Deposit d;
  for (auto* v : {&d.weight, &d.density, &d.velocity_x, &d.velocity_y, &d.pressure, &d.mass,
                  &d.momentum_x, &d.momentum_y, &d.energy}) {
    v->assign(cells, 0.0);
  }
  const double inverse_area = 1.0 / g.cell_area();
  // Serial scatter: particles of neighbouring cells write the same cells, and the sums must not
  // depend on the thread count (bit-reproducible runs).
  for (std::size_t n = 0; n < p.count; ++n) {
    const Stencil s = bilinear_stencil(g, p.x[n], p.y[n]);
    const double speed2 = p.velocity_x[n] * p.velocity_x[n] + p.velocity_y[n] * p.velocity_y[n];
    const double total_energy = p.mass[n] * (p.internal_energy[n] + 0.5 * speed2);
    for (int corner = 0; corner < 4; ++corner) {
      const double w = s.weight[static_cast<std::size_t>(corner)];
      if (w == 0.0) continue;
      const int raw_i = s.i + (corner & 1), raw_j = s.j + (corner >> 1);
      const int i = interior_index(raw_i, g.nx, sides.periodic_x);
      const int j = interior_index(raw_j, g.ny, sides.periodic_y);
      // The share that falls across a reflecting wall is the mirror particle's: its normal
      // velocity is the opposite one.
      const bool mirrored_x =
          (raw_i < 0 && sides.reflect_x_low) || (raw_i >= g.nx && sides.reflect_x_high);
      const bool mirrored_y =
          (raw_j < 0 && sides.reflect_y_low) || (raw_j >= g.ny && sides.reflect_y_high);
      const double vx = mirrored_x ? -p.velocity_x[n] : p.velocity_x[n];
      const double vy = mirrored_y ? -p.velocity_y[n] : p.velocity_y[n];
      const std::size_t c = static_cast<std::size_t>(j) * g.nx + i;
      d.weight[c] += w;
      d.density[c] += w * p.density[n];
      d.velocity_x[c] += w * vx;
      d.velocity_y[c] += w * vy;
      d.pressure[c] += w * p.pressure[n];
      d.mass[c] += w * p.mass[n] * inverse_area;
      d.momentum_x[c] += w * p.mass[n] * vx * inverse_area;
      d.momentum_y[c] += w * p.mass[n] * vy * inverse_area;
      d.energy[c] += w * total_energy * inverse_area;
    }
  }
  return d;
}

}  // namespace blast::hybrid
