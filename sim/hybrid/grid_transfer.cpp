// See grid_transfer.hpp.
#include "hybrid/grid_transfer.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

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

/// Where a ghost-cell index along one axis lands: across a periodic axis the interior cell it
/// stands for; across a reflecting side its mirror image (index -1 - k stands for k), with the
/// normal velocity reversed (`mirrored`); beyond an outflow side the edge cell (folded back, so
/// nothing is lost).
int interior_index(int index, int count, bool periodic, bool reflect_low, bool reflect_high,
                   bool& mirrored) {
  mirrored = false;
  if (periodic) return (index % count + count) % count;
  if (index < 0) {
    mirrored = reflect_low;
    return reflect_low ? std::min(-1 - index, count - 1) : 0;
  }
  if (index >= count) {
    mirrored = reflect_high;
    return reflect_high ? std::max(2 * count - 1 - index, 0) : count - 1;
  }
  return index;
}

/// Particle n's total energy m (e + |v|^2 / 2), which every share of it carries.
double total_energy(const DepositingParticles& p, std::size_t n) {
  const double speed2 = p.velocity_x[n] * p.velocity_x[n] + p.velocity_y[n] * p.velocity_y[n];
  return p.mass[n] * (p.internal_energy[n] + 0.5 * speed2);
}

/// Adds weight w of particle n (total energy `energy`) to interior cell (i, j).
void accumulate(Deposit& d, const GridGeometry& g, const DepositingParticles& p, std::size_t n,
                double energy, int i, int j, double w, bool mirrored_x, bool mirrored_y) {
  // The share that falls across a reflecting wall is the mirror particle's: its normal velocity
  // is the opposite one.
  const double vx = mirrored_x ? -p.velocity_x[n] : p.velocity_x[n];
  const double vy = mirrored_y ? -p.velocity_y[n] : p.velocity_y[n];
  const double inverse_area = 1.0 / g.cell_area();
  const std::size_t c = static_cast<std::size_t>(j) * g.nx + i;
  d.weight[c] += w;
  d.density[c] += w * p.density[n];
  d.velocity_x[c] += w * vx;
  d.velocity_y[c] += w * vy;
  d.pressure[c] += w * p.pressure[n];
  d.mass[c] += w * p.mass[n] * inverse_area;
  d.momentum_x[c] += w * p.mass[n] * vx * inverse_area;
  d.momentum_y[c] += w * p.mass[n] * vy * inverse_area;
  d.energy[c] += w * energy * inverse_area;
}

/// The shares along one axis of a Gaussian exp(-(x - centre)^2 / h^2) / (sqrt(pi) h), cut at
/// 3h, in the cells [first, first + shares.size()) of width `width` from `origin`; they sum to 1.
void axis_shares(double centre, double h, double origin, double width, int first,
                 std::vector<double>& shares) {
  double sum = 0.0;
  for (std::size_t k = 0; k < shares.size(); ++k) {
    const double low = origin + (first + static_cast<double>(k)) * width;
    const double a = std::max(low, centre - 3.0 * h), b = std::min(low + width, centre + 3.0 * h);
    shares[k] = b > a ? 0.5 * (std::erf((b - centre) / h) - std::erf((a - centre) / h)) : 0.0;
    sum += shares[k];
  }
  for (double& share : shares) share /= sum;
}

}  // namespace

Deposit deposit_particles(const GridGeometry& g, const DepositingParticles& p, GridSides sides,
                          DepositKernel kernel) {
  const std::size_t cells = static_cast<std::size_t>(g.nx) * g.ny;
  Deposit d;
  for (auto* v : {&d.weight, &d.density, &d.velocity_x, &d.velocity_y, &d.pressure, &d.mass,
                  &d.momentum_x, &d.momentum_y, &d.energy}) {
    v->assign(cells, 0.0);
  }
  auto cell_x = [&](int raw, bool& mirrored) {
    return interior_index(raw, g.nx, sides.periodic_x, sides.reflect_x_low, sides.reflect_x_high,
                          mirrored);
  };
  auto cell_y = [&](int raw, bool& mirrored) {
    return interior_index(raw, g.ny, sides.periodic_y, sides.reflect_y_low, sides.reflect_y_high,
                          mirrored);
  };
  // Serial scatter: particles of neighbouring cells write the same cells, and the sums must not
  // depend on the thread count (bit-reproducible runs).
  if (!kernel.enabled) {
    for (std::size_t n = 0; n < p.count; ++n) {
      const Stencil s = bilinear_stencil(g, p.x[n], p.y[n]);
      const double energy = total_energy(p, n);
      for (int corner = 0; corner < 4; ++corner) {
        const double w = s.weight[static_cast<std::size_t>(corner)];
        if (w == 0.0) continue;
        bool mirrored_x = false, mirrored_y = false;
        const int i = cell_x(s.i + (corner & 1), mirrored_x);
        const int j = cell_y(s.j + (corner >> 1), mirrored_y);
        accumulate(d, g, p, n, energy, i, j, w, mirrored_x, mirrored_y);
      }
    }
    return d;
  }
  std::vector<double> share_x, share_y;
  for (std::size_t n = 0; n < p.count; ++n) {
    const double h = std::min(p.smoothing_length[n], kernel.max_smoothing_length);
    const int i0 = static_cast<int>(std::floor((p.x[n] - 3.0 * h - g.x_min) / g.dx));
    const int i1 = static_cast<int>(std::floor((p.x[n] + 3.0 * h - g.x_min) / g.dx));
    const int j0 = static_cast<int>(std::floor((p.y[n] - 3.0 * h - g.y_min) / g.dy));
    const int j1 = static_cast<int>(std::floor((p.y[n] + 3.0 * h - g.y_min) / g.dy));
    share_x.resize(static_cast<std::size_t>(i1 - i0 + 1));
    share_y.resize(static_cast<std::size_t>(j1 - j0 + 1));
    axis_shares(p.x[n], h, g.x_min, g.dx, i0, share_x);
    axis_shares(p.y[n], h, g.y_min, g.dy, j0, share_y);
    const double energy = total_energy(p, n);
    for (int raw_j = j0; raw_j <= j1; ++raw_j) {
      bool mirrored_y = false;
      const int j = cell_y(raw_j, mirrored_y);
      for (int raw_i = i0; raw_i <= i1; ++raw_i) {
        const double w = share_x[static_cast<std::size_t>(raw_i - i0)] *
                         share_y[static_cast<std::size_t>(raw_j - j0)];
        if (w == 0.0) continue;
        bool mirrored_x = false;
        const int i = cell_x(raw_i, mirrored_x);
        accumulate(d, g, p, n, energy, i, j, w, mirrored_x, mirrored_y);
      }
    }
  }
  return d;
}

}  // namespace blast::hybrid
