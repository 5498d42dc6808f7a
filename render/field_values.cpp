// See field_values.hpp.
#include "render/field_values.hpp"

#include <cmath>
#include <limits>

namespace blast::render {
namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

Primitive cell_primitive(const ConservedFields& u, const IdealGas& gas, std::size_t k) {
  return gas.to_primitive({u.density[k], u.momentum_x[k], u.momentum_y[k], u.energy[k]});
}

/// |grad rho| at cell (i, j) by central differences; the ghost cells supply the neighbours of
/// the edge cells.
double density_gradient(const GridView& grid, int i, int j) {
  const GridGeometry& g = *grid.geometry;
  const CellField& rho = grid.conserved->density;
  const double gx = (rho[g.index(i + 1, j)] - rho[g.index(i - 1, j)]) / (2.0 * g.dx);
  const double gy = (rho[g.index(i, j + 1)] - rho[g.index(i, j - 1)]) / (2.0 * g.dy);
  return std::sqrt(gx * gx + gy * gy);
}

}  // namespace

double primitive_value(RenderField field, const Primitive& q, const IdealGas& gas) {
  switch (field) {
    case RenderField::density:
      return q.density;
    case RenderField::pressure:
      return q.pressure;
    case RenderField::velocity_x:
      return q.velocity_x;
    case RenderField::velocity_y:
      return q.velocity_y;
    case RenderField::speed:
      return std::hypot(q.velocity_x, q.velocity_y);
    case RenderField::internal_energy:
      return gas.specific_internal_energy(q.density, q.pressure);
    case RenderField::schlieren:
      return k_nan;
  }
  return k_nan;
}

double grid_cell_value(const GridView& grid, const IdealGas& gas, RenderField field, int i, int j) {
  if (field == RenderField::schlieren) return density_gradient(grid, i, j);
  return primitive_value(field, cell_primitive(*grid.conserved, gas, grid.geometry->index(i, j)),
                         gas);
}

void grid_field_values(const GridView& grid, const IdealGas& gas, RenderField field,
                       std::vector<float>& out) {
  const GridGeometry& g = *grid.geometry;
  out.resize(static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny));
  if (field == RenderField::density) {
    // A copy, bound by memory: one thread does it in about 0.5 ms for 1024^2 cells, while
    // waking a second one cost 5-20 ms on a loaded 2-core machine.
    for (int j = 0; j < g.ny; ++j) {
      const double* rho = grid.conserved->density.data() + g.index(0, j);
      float* row = out.data() + static_cast<std::size_t>(j) * g.nx;
      for (int i = 0; i < g.nx; ++i) row[i] = static_cast<float>(rho[i]);
    }
    return;
  }
#pragma omp parallel for schedule(static)
  for (int j = 0; j < g.ny; ++j) {
    float* row = out.data() + static_cast<std::size_t>(j) * g.nx;
    for (int i = 0; i < g.nx; ++i) {
      row[i] = static_cast<float>(grid_cell_value(grid, gas, field, i, j));
    }
  }
}

double particle_value(RenderField field, const ParticleView& p, std::size_t k) {
  switch (field) {
    case RenderField::density:
      return p.density[k];
    case RenderField::pressure:
      return p.pressure[k];
    case RenderField::velocity_x:
      return p.velocity_x[k];
    case RenderField::velocity_y:
      return p.velocity_y[k];
    case RenderField::speed:
      return std::hypot(p.velocity_x[k], p.velocity_y[k]);
    case RenderField::internal_energy:
      return p.internal_energy[k];
    case RenderField::schlieren:
      return k_nan;
  }
  return k_nan;
}

std::string field_label(RenderField field) {
  switch (field) {
    case RenderField::density:
      return "density";
    case RenderField::pressure:
      return "pressure";
    case RenderField::velocity_x:
      return "velocity x";
    case RenderField::velocity_y:
      return "velocity y";
    case RenderField::speed:
      return "speed";
    case RenderField::internal_energy:
      return "specific internal energy";
    case RenderField::schlieren:
      return "|grad density|";
  }
  return "?";
}

}  // namespace blast::render
