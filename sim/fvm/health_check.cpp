// See health_check.hpp.
#include "fvm/health_check.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace blast {

std::string BadCell::describe() const {
  std::ostringstream out;
  out.precision(6);
  out << "cell (" << i << ", " << j << ") at (" << x << ", " << y << "): density "
      << state.density << ", pressure " << state.pressure << ", velocity (" << state.velocity_x
      << ", " << state.velocity_y << ")";
  if (bad_cells > 1) out << "; " << bad_cells << " bad cells in all";
  return out.str();
}

bool all_interior_physical(const GridGeometry& g, const ConservedFields& fields) {
  long bad = 0;
#pragma omp parallel for reduction(+ : bad) schedule(static)
  for (int j = 0; j < g.ny; ++j) {
    const std::size_t row = g.index(0, j);
    const double* rho = fields.density.data() + row;
    const double* mx = fields.momentum_x.data() + row;
    const double* my = fields.momentum_y.data() + row;
    const double* energy = fields.energy.data() + row;
#pragma omp simd reduction(+ : bad)
    for (int i = 0; i < g.nx; ++i) {
      // 2 rho E - |m|^2 = 2 rho^2 p / (gamma - 1): NaN or infinite if anything is, and the
      // comparisons are false for NaN.
      const double margin = 2.0 * rho[i] * energy[i] - (mx[i] * mx[i] + my[i] * my[i]);
      const bool good = rho[i] > 0.0 && margin > 0.0 &&
                        std::abs(margin) <= std::numeric_limits<double>::max();
      bad += !good;
    }
  }
  return bad == 0;
}

std::optional<BadCell> find_bad_cell(const GridGeometry& g, const ConservedFields& fields,
                                     const IdealGas& gas) {
  if (all_interior_physical(g, fields)) return std::nullopt;  // the common case, cheaply
  long bad = 0;
  long first = -1;  // j * nx + i of the first bad cell
#pragma omp parallel for reduction(+ : bad) schedule(static)
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t k = g.index(i, j);
      const Primitive q = gas.to_primitive(
          {fields.density[k], fields.momentum_x[k], fields.momentum_y[k], fields.energy[k]});
      const bool good = std::isfinite(q.density) && std::isfinite(q.pressure) &&
                        std::isfinite(q.velocity_x) && std::isfinite(q.velocity_y) &&
                        q.density > 0.0 && q.pressure > 0.0;
      if (!good) {
        ++bad;
        const long flat = static_cast<long>(j) * g.nx + i;
#pragma omp critical(blast_bad_cell)
        if (first < 0 || flat < first) first = flat;
      }
    }
  }
  if (bad == 0) return std::nullopt;
  BadCell cell;
  cell.i = static_cast<int>(first % g.nx);
  cell.j = static_cast<int>(first / g.nx);
  cell.x = g.x_center(cell.i);
  cell.y = g.y_center(cell.j);
  const std::size_t k = g.index(cell.i, cell.j);
  cell.state = gas.to_primitive(
      {fields.density[k], fields.momentum_x[k], fields.momentum_y[k], fields.energy[k]});
  cell.bad_cells = bad;
  return cell;
}

}  // namespace blast
