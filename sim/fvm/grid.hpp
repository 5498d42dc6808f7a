// The uniform 2D Cartesian grid with ghost cells, and the fields that live on it.
//
// Layout (ng = ghost_cells, shown for ng = 2; the interior is nx x ny):
//
//        i = -ng  ...  -1 | 0  ...  nx-1 | nx  ...  nx+ng-1
//   j = ny+ng-1  g  g     |  g  ...   g  |  g  g
//        ...     g  g     |  g  ...   g  |  g  g
//   j = ny-1     g  g     |  interior    |  g  g
//        ...     g  g     |  cells       |  g  g
//   j = 0        g  g     |  (i, j)      |  g  g
//   j = -1       g  g     |  g  ...   g  |  g  g
//   j = -ng      g  g     |  g  ...   g  |  g  g
//
// Cell (i, j) covers [x_min + i dx, x_min + (i+1) dx] x [y_min + j dy, y_min + (j+1) dy].
// Storage is row-major with x fastest: index(i, j) = (j + ng) * stride + (i + ng), so a row of
// cells is contiguous and inner loops over i vectorise.
#pragma once

#include <cstddef>
#include <vector>

namespace blast {

/// Index ranges of the grid. `interior` = [0, n), `with_ghosts` = [-ng, n + ng).
struct IndexRange {
  int begin = 0;
  int end = 0;  // one past the last
};

struct GridGeometry {
  int nx = 0, ny = 0;   ///< interior cells
  int ghost_cells = 4;  ///< ng
  double x_min = 0.0, y_min = 0.0;
  double dx = 1.0, dy = 1.0;

  [[nodiscard]] int stride() const { return nx + 2 * ghost_cells; }
  [[nodiscard]] int rows() const { return ny + 2 * ghost_cells; }
  [[nodiscard]] std::size_t size() const {
    return static_cast<std::size_t>(stride()) * static_cast<std::size_t>(rows());
  }
  [[nodiscard]] std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j + ghost_cells) * static_cast<std::size_t>(stride()) +
           static_cast<std::size_t>(i + ghost_cells);
  }
  [[nodiscard]] IndexRange interior_x() const { return {0, nx}; }
  [[nodiscard]] IndexRange interior_y() const { return {0, ny}; }
  [[nodiscard]] IndexRange with_ghosts_x() const { return {-ghost_cells, nx + ghost_cells}; }
  [[nodiscard]] IndexRange with_ghosts_y() const { return {-ghost_cells, ny + ghost_cells}; }
  [[nodiscard]] double x_center(int i) const { return x_min + (i + 0.5) * dx; }
  [[nodiscard]] double y_center(int j) const { return y_min + (j + 0.5) * dy; }
  [[nodiscard]] double cell_area() const { return dx * dy; }
};

/// One scalar per cell, ghosts included.
using CellField = std::vector<double>;

/// The conserved variables of the 2D Euler equations, one array each (struct of arrays: the
/// sweeps read one variable along a row at a time, and contiguous rows vectorise).
struct ConservedFields {
  CellField density;     ///< rho
  CellField momentum_x;  ///< rho u
  CellField momentum_y;  ///< rho v
  CellField energy;      ///< rho E, total energy per unit volume

  void resize(std::size_t n) {
    density.assign(n, 0.0);
    momentum_x.assign(n, 0.0);
    momentum_y.assign(n, 0.0);
    energy.assign(n, 0.0);
  }
};

/// The primitive variables (rho, u, v, p) plus the sound speed, recomputed from ConservedFields.
struct PrimitiveFields {
  CellField density;
  CellField velocity_x;
  CellField velocity_y;
  CellField pressure;
  CellField sound_speed;

  void resize(std::size_t n) {
    density.assign(n, 0.0);
    velocity_x.assign(n, 0.0);
    velocity_y.assign(n, 0.0);
    pressure.assign(n, 0.0);
    sound_speed.assign(n, 0.0);
  }
};

}  // namespace blast
