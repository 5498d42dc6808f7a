// The stages of the CTU step (fvm-scheme-notes.md, "One step") as kernels on one row of cells or
// faces, for the tiled sweep of ctu_solver.cpp. Each kernel is one vectorised loop over local
// columns [begin, end) of a tile; pointers are positioned so that [i] is local column i (i may be
// negative: a row's data start ng columns before its first cell).
//
// Both axes use the same kernels in the face frame (normal, tangential): neighbours along the
// axis are `offset` apart (1 along x, the grid stride along y), so the x and y sweeps do the same
// floating-point operations and an x <-> y mirrored flow gives bit-identical results.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "eos/ideal_gas.hpp"
#include "fvm/reconstruction.hpp"
#include "fvm/riemann_rows.hpp"

namespace blast::ctu {

/// Step 3, one cell: c = sqrt(gamma max(p, 0) / rho), as CtuSolver::update_primitives has it.
[[nodiscard]] BLAST_VECTOR_INLINE double cell_sound_speed(double density, double pressure,
                                                          double gamma) {
  return std::sqrt(gamma * std::max(pressure, 0.0) / density);
}

/// Cell primitives seen along one axis: velocities in the face frame, neighbours `offset` apart.
struct AxisCells {
  const double* density;
  const double* normal_velocity;
  const double* tangential_velocity;
  const double* pressure;
  const double* sound_speed;
  std::ptrdiff_t offset;
};

/// Step 4a, one axis: out[i] = flattening_1d of cell i along the axis.
void flattening_1d_row(const double* pressure, const double* normal_velocity, std::ptrdiff_t offset,
                       const FlatteningParams& params, int begin, int end, double* out);

/// Step 4a: xi = min(xi_x, xi_x(upstream in x), xi_y, xi_y(upstream in y)). `xi_x` is this row's
/// x coefficient, the xi_y rows are those of the rows below, at and above; `pressure` is this row
/// of the grid (`stride` to the next row).
void flattening_row(const double* pressure, std::ptrdiff_t stride, const double* xi_x,
                    const double* xi_y_below, const double* xi_y, const double* xi_y_above,
                    int begin, int end, double* out);

/// Four rows of cell values (rho, u, v, p), Cartesian.
struct PrimitiveRows {
  double* density;
  double* velocity_x;
  double* velocity_y;
  double* pressure;
};

/// Cell primitives (rho, u, v, p) of a row, Cartesian: the sources of the slopes.
struct PrimitiveCells {
  const double* density;
  const double* velocity_x;
  const double* velocity_y;
  const double* pressure;
};

/// MC slopes along an axis of the four primitives: out.f[i] = mc_slope(f[i - offset], f[i],
/// f[i + offset]) (the fourth-order limiter uses them at a cell's neighbours).
void mc_slope_row(const PrimitiveCells& cells, std::ptrdiff_t offset, int begin, int end,
                  const PrimitiveRows& out);

/// Inputs of steps 4b-5 for one row along one axis.
struct TraceInputs {
  AxisCells cells;
  const double* flattening;  ///< xi per cell (a row of ones without flattening)
  /// MC slopes of the neighbours i - offset (minus) and i + offset (plus) of (rho, u_n, u_t, p),
  /// for the fourth-order limiter; null for the MC limiter.
  const double* mc_minus[4];
  const double* mc_plus[4];
  double dt_over_dx;
};

/// Steps 4b-5: limited slopes times xi, then characteristic tracing. Cell i gives
/// high_face_left[i] (left state of its high face) and low_face_right[i] (right state of its low
/// face); a non-physical traced state falls back to the cell's own state. Returns the number of
/// fallbacks among cells [count_begin, count_end).
std::int64_t trace_row(const TraceInputs& in, int begin, int end, int count_begin, int count_end,
                       const FaceStateRow& high_face_left, const FaceStateRow& low_face_right);

/// Step 9a: out[i] = div u at the corner (i - 1/2, j - 1/2) of cell (i, j), whose velocities are
/// at [i] (the row below at [i - stride]); two-cell averages (Colella & Woodward 1984, eq. 4.5).
void corner_divergence_row(const double* velocity_x, const double* velocity_y,
                           std::ptrdiff_t stride, double dx, double dy, int begin, int end,
                           double* out);

/// Step 7: the face states of a row corrected by the transverse flux difference of the cell they
/// were traced from, across_high[i] - across_low[i] (fluxes of the other axis, in its face frame),
/// in conservative form. A non-physical corrected state keeps the traced one; returns the number
/// of those among faces [count_begin, count_end).
std::int64_t corrected_row(const FaceStateRow& traced, const FaceFluxRow& across_low,
                           const FaceFluxRow& across_high, double dt_over_2d_across,
                           const IdealGas& gas, int begin, int end, int count_begin, int count_end,
                           const FaceStateRow& out);

/// Conserved variables of cells in the face frame of an axis.
struct AxisConserved {
  const double* density;
  const double* normal_momentum;
  const double* tangential_momentum;
  const double* energy;
};

/// Step 9b: flux[i] += nu (U[i - offset] - U[i]) with nu = cvisc max(-div spacing, 0), div the
/// mean of the face's two corners corner_a[i], corner_b[i].
void add_viscosity_row(const FaceFluxRow& flux, const double* corner_a, const double* corner_b,
                       const AxisConserved& cells, std::ptrdiff_t offset, double viscosity,
                       double spacing, int begin, int end);

/// Step 3 for a row of cells: (rho, u, v, p) of cells [begin, end) by IdealGas::to_primitive,
/// written to both `out` and `copy` (the two slots of a row in TileRows::cells).
void primitive_row(const AxisConserved& cells, const IdealGas& gas, int begin, int end,
                   const PrimitiveRows& out, const PrimitiveRows& copy);

/// Step 3, sound speeds: out[i] = cell_sound_speed(density[i], pressure[i]) on [begin, end).
void sound_speed_row(const double* density, const double* pressure, double gamma, int begin,
                     int end, double* out);

/// Conserved variables of a row of cells, Cartesian.
struct ConservedRow {
  double* density;
  double* momentum_x;
  double* momentum_y;
  double* energy;
};

/// Step 10: updated[i] = old[i] + dt/dx (F_x[i] - F_x[i + 1]) + dt/dy (F_y,below[i] -
/// F_y,above[i]) for every conserved variable; the fluxes are in their face frames.
void update_row(const AxisConserved& old, const ConservedRow& updated, const FaceFluxRow& flux_x,
                const FaceFluxRow& flux_y_below, const FaceFluxRow& flux_y_above, double dt_dx,
                double dt_dy, int begin, int end);

/// The rows a tile sweep keeps, carved out of one buffer per thread. Rings hold the last two or
/// three rows of a stage; `ring2(r)` / `ring3(r)` pick row r's slot.
struct TileRows {
  /// Primitives of the rows around row r, computed from the conserved state as the sweep goes
  /// (rather than read from a grid-wide array made by a pass of their own). Sweeping row r
  /// reads rows r - 1 .. r + 3, so kCellSlots rows are kept, in a ring; every row is stored
  /// twice, in slots k and k + kCellSlots, so that any kCellSlots consecutive rows lie
  /// `cell_stride` apart and the kernels reach neighbours along y by a fixed offset.
  static constexpr int kCellSlots = 5;
  PrimitiveRows cells;         ///< slot 0 of each variable; slot k is k * cell_stride further
  std::ptrdiff_t cell_stride;  ///< doubles from one slot to the next
  double* sound_speed;         ///< c of row r
  double* flattening_y[3];     ///< xi_y, rows r - 1 .. r + 1
  double* flattening_x;        ///< xi_x of row r
  double* flattening;          ///< xi of row r (all ones without flattening)
  PrimitiveRows mc_x;          ///< MC slopes along x of row r
  PrimitiveRows mc_y[3];       ///< MC slopes along y, rows r - 1 .. r + 1
  FaceStateRow left_x[2], right_x[2];  ///< traced x-face states, rows r - 1, r
  FaceStateRow top[2];                 ///< traced left states of the y faces above rows r - 1, r
  FaceStateRow bottom;                 ///< traced right states of the y faces below row r
  FaceFluxRow predictor_x[2];          ///< step 6, x faces of rows r - 1, r
  FaceFluxRow predictor_y[2];          ///< step 6, y faces below rows r - 1, r
  FaceFluxRow flux_y[2];               ///< step 8-9, y faces below rows r - 1, r
  FaceFluxRow flux_x;                  ///< step 8-9, x faces of row r - 1
  double* corners[2];                  ///< div u at the corners below rows r - 1, r
  FaceStateRow corrected_left, corrected_right;  ///< step 7 results, before the solve

  /// Views `storage` (resized if needed) as rows of `width` cells plus `ghost` on each side.
  TileRows(std::vector<double>& storage, int width, int ghost);
  /// Doubles of storage the rows of a tile `width` cells wide need.
  [[nodiscard]] static std::size_t storage_size(int width, int ghost);

  static int ring2(int r) { return r & 1; }
  static int ring3(int r) { return ((r % 3) + 3) % 3; }
  static int ring_cells(int r) { return ((r % kCellSlots) + kCellSlots) % kCellSlots; }
  /// Offset from `cells` of row `row`'s slot in the window of rows first .. first + 4.
  [[nodiscard]] std::ptrdiff_t cell_slot(int first, int row) const {
    return (ring_cells(first) + (row - first)) * cell_stride;
  }
};

}  // namespace blast::ctu
