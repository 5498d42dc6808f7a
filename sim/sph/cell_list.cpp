// See cell_list.hpp.
#include "sph/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <stdexcept>

namespace blast::sph {

void CellList::build(const double* x, const double* y, std::size_t n, double cell_size) {
  if (!(cell_size > 0.0) || !std::isfinite(cell_size)) {
    throw std::invalid_argument("cell list: the cell size must be positive and finite");
  }
  if (n >= std::numeric_limits<std::uint32_t>::max()) {
    throw std::length_error("cell list: too many particles for 32-bit indices");
  }
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  double y_min = x_min, y_max = x_max;
  for (std::size_t k = 0; k < n; ++k) {
    // A NaN coordinate would pass every bound check of cell_coordinate and index far outside
    // the cells (a crash, not a message): stop with the particle instead.
    if (!std::isfinite(x[k]) || !std::isfinite(y[k])) {
      throw std::domain_error("cell list: particle " + std::to_string(k) +
                              " has a non-finite position (" + std::to_string(x[k]) + ", " +
                              std::to_string(y[k]) + ")");
    }
    x_min = std::min(x_min, x[k]), x_max = std::max(x_max, x[k]);
    y_min = std::min(y_min, y[k]), y_max = std::max(y_max, y[k]);
  }
  if (n == 0) x_min = x_max = y_min = y_max = 0.0;
  // Coarser cells if a few stray particles would make the grid huge (any cell size is correct).
  double cell = cell_size;
  const double cells_wanted = (x_max - x_min) / cell * ((y_max - y_min) / cell);
  const double cells_allowed = 4.0 * static_cast<double>(n) + 1024.0;
  if (cells_wanted > cells_allowed) cell *= std::sqrt(cells_wanted / cells_allowed);
  inv_cell_ = 1.0 / cell;
  x0_ = x_min, y0_ = y_min;
  nx_ = static_cast<int>((x_max - x_min) * inv_cell_) + 1;
  ny_ = static_cast<int>((y_max - y_min) * inv_cell_) + 1;

  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  std::vector<std::uint32_t>& cell_of = cell_of_;
  cell_of.resize(n);
  cell_start_.assign(cells + 1, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t c =
        static_cast<std::size_t>(cell_coordinate(y[k], y0_, ny_)) * static_cast<std::size_t>(nx_) +
        static_cast<std::size_t>(cell_coordinate(x[k], x0_, nx_));
    cell_of[k] = static_cast<std::uint32_t>(c);
    ++cell_start_[c + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  // Stable counting sort: within a cell, points keep their index order.
  std::vector<std::uint32_t>& next = next_;
  next.assign(cell_start_.begin(), cell_start_.end() - 1);
  order_.resize(n);
  for (std::size_t k = 0; k < n; ++k) order_[next[cell_of[k]]++] = static_cast<std::uint32_t>(k);
  sorted_x_.resize(n);
  sorted_y_.resize(n);
  sorted_cell_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    sorted_x_[k] = x[order_[k]];
    sorted_y_[k] = y[order_[k]];
    sorted_cell_[k] = cell_of[order_[k]];
  }
}

}  // namespace blast::sph
