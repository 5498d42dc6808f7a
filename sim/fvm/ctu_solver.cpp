// The unsplit CTU step; see ctu_solver.hpp. Step numbers refer to
// ../shared/reference/fvm-scheme-notes.md, "One step".
//
// Organisation. Step 1 (ghost cells) is a pass over the grid's edges. Steps 3-10 then run on
// tiles: rectangles of up to 1024 columns by a strip of rows, shared out to the threads
// dynamically. A tile is swept row by row, bottom to top; at row r it runs step 3 for row r + 3,
// steps 4-6 for row r, steps 7-9 for the y faces below row r and the x faces of row r - 1, and
// step 10 for row r - 1. Each stage keeps only its last few rows (ctu::TileRows, 128 rows of the
// tile's width), so that the primitives, traced states and fluxes stay in L2 instead of going
// through some 40 grid-sized arrays. The primitives in particular are not read from
// primitives_: a grid-wide pass that writes 5 arrays and a sweep that reads them back cost more
// memory traffic than the division and square root per cell that the halo rows of a tile
// (4 below, 3 above) compute twice. The kernels are in ctu_rows.cpp, the row-wise Riemann
// solvers in riemann_rows.cpp.
//
// Index ranges of a tile, in its local columns [0, w) and rows [j0, j1) (ng >= 4 ghost cells):
//   primitives                  columns [-4, w + 3], rows [j0 - 4, j1 + 3]
//   x flattening, x MC slopes   columns [-2, w + 1]       (p at +-2, MC4 needs MC at +-1)
//   y flattening, y MC slopes   rows [j0 - 2, j1 + 1]
//   xi, slopes, tracing         columns [-1, w], rows [j0 - 1, j1]
//   predictor x fluxes          faces [0, w], rows [j0 - 1, j1]
//   predictor y fluxes          columns [-1, w], faces below rows [j0, j1]
//   corrected x fluxes          faces [0, w], rows [j0, j1)
//   corrected y fluxes          columns [0, w), faces below rows [j0, j1]
// These are exactly the states and fluxes the interior update needs. Faces on a tile's edge are
// computed by both tiles that share them, the same way. Step 10 reads conserved_ (the viscous
// fluxes need U on both sides of a face) and writes updated_, so no tile writes what another
// reads; the two are swapped at the end.
//
// advance() leaves primitives_ as they were: the run loop calls update_primitives() for the
// time step (and the hybrid for its flags), so the grid-wide pass is made once per step.
#include "fvm/ctu_solver.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "fvm/ctu_rows.hpp"
#include "fvm/health_check.hpp"
#include "fvm/riemann_rows.hpp"

namespace blast {

namespace {

// Tiling. Wider tiles stream the grid's rows in longer runs (measured: 1024 columns ~10% faster
// than 256); 1024 columns of TileRows are ~1 MB, about what L2 holds (since the cell primitives
// moved into TileRows, 512 columns measured no different at 1024^2). The two halo rows of a
// strip are traced twice, so strips should not be too short; a few tiles per thread let a core
// slowed down by other work hand its share to the others.
constexpr int kTileColumns = 1024;
constexpr int kMinTileRows = 16;
constexpr int kTilesPerThread = 4;

int tile_columns(const GridGeometry& g) {
  const int tiles_x = (g.nx + kTileColumns - 1) / kTileColumns;
  return (g.nx + tiles_x - 1) / tiles_x;
}

/// Copies the ghost cells of `from` into `to` (the interior is left alone).
void copy_ghost_cells(const GridGeometry& g, const ConservedFields& from, ConservedFields& to) {
  const int ng = g.ghost_cells;
  auto copy = [&](std::size_t begin, std::size_t end) {
    for (auto [source, target] :
         {std::pair{&from.density, &to.density}, std::pair{&from.momentum_x, &to.momentum_x},
          std::pair{&from.momentum_y, &to.momentum_y}, std::pair{&from.energy, &to.energy}}) {
      std::copy(source->begin() + begin, source->begin() + end, target->begin() + begin);
    }
  };
  for (int j = -ng; j < g.ny + ng; ++j) {
    if (j < 0 || j >= g.ny) {
      copy(g.index(-ng, j), g.index(g.nx + ng - 1, j) + 1);
    } else {
      copy(g.index(-ng, j), g.index(0, j));
      copy(g.index(g.nx, j), g.index(g.nx + ng - 1, j) + 1);
    }
  }
}

}  // namespace

CtuSolver::CtuSolver(const GridGeometry& geometry, const BoundarySet& boundaries,
                     const IdealGas& gas, const FvmParams& params)
    : geometry_(geometry), boundaries_(boundaries), gas_(gas), params_(params) {
  if (geometry_.ghost_cells < 4) {
    throw std::invalid_argument("the CTU scheme needs at least 4 ghost cells");
  }
  if (geometry_.nx < geometry_.ghost_cells || geometry_.ny < geometry_.ghost_cells) {
    // Ghost cells are filled from the first ng interior cells of each side.
    throw std::invalid_argument("the grid needs at least as many cells per axis as ghost cells (" +
                                std::to_string(geometry_.ghost_cells) + ")");
  }
  const std::size_t n = geometry_.size();
  conserved_.resize(n);
  primitives_.resize(n);
  updated_.resize(n);
}

std::size_t CtuSolver::memory_bytes(const GridGeometry& geometry, const FvmParams&) {
  // conserved 4, updated 4, primitives 5 (for the time step); the rows of one tile per thread
  const std::size_t arrays = 4 + 4 + 5;
  const std::size_t rows =
      ctu::TileRows::storage_size(tile_columns(geometry), geometry.ghost_cells);
  return (arrays * geometry.size() + rows * static_cast<std::size_t>(omp_get_max_threads())) *
         sizeof(double);
}

// Steps 1 and 3: ghost cells, then q = (rho, u, v, p) and c in every cell.
void CtuSolver::update_primitives() {
  fill_ghost_cells(geometry_, boundaries_, conserved_);
  const GridGeometry& g = geometry_;
  const auto& u = conserved_;
  auto& q = primitives_;
  const double gamma = gas_.gamma;
#pragma omp parallel for schedule(static)
  for (int j = -g.ghost_cells; j < g.ny + g.ghost_cells; ++j) {
    const std::size_t row = g.index(-g.ghost_cells, j);
    const double* density = u.density.data() + row;
    const double* momentum_x = u.momentum_x.data() + row;
    const double* momentum_y = u.momentum_y.data() + row;
    const double* energy = u.energy.data() + row;
#pragma omp simd
    for (int i = 0; i < g.stride(); ++i) {
      const double velocity_x = momentum_x[i] / density[i];
      const double velocity_y = momentum_y[i] / density[i];
      const double kinetic = 0.5 * (momentum_x[i] * velocity_x + momentum_y[i] * velocity_y);
      const double pressure = (gamma - 1.0) * (energy[i] - kinetic);
      q.density[row + i] = density[i];
      q.velocity_x[row + i] = velocity_x;
      q.velocity_y[row + i] = velocity_y;
      q.pressure[row + i] = pressure;
      q.sound_speed[row + i] = ctu::cell_sound_speed(density[i], pressure, gamma);
    }
  }
}

// Step 2 (without the first-step factor and growth cap, which belong to the run's time control).
double CtuSolver::cfl_time_step() const {
  const auto& q = primitives_;
  const GridGeometry& g = geometry_;
  double dt = std::numeric_limits<double>::infinity();
#pragma omp parallel for reduction(min : dt) schedule(static)
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t k = g.index(i, j);
      const double c = q.sound_speed[k];
      const double dt_x = g.dx / (std::abs(q.velocity_x[k]) + c);
      const double dt_y = g.dy / (std::abs(q.velocity_y[k]) + c);
      dt = std::min(dt, std::min(dt_x, dt_y));
    }
  }
  return params_.cfl * dt;
}

void CtuSolver::advance(double dt) {
  advance_once(dt);
  if (all_interior_physical(geometry_, conserved_)) return;
  // After advance_once's swap, updated_ holds the step's start, ghost cells and all.
  std::swap(conserved_, updated_);
  advance_first_order(dt);
  ++fallbacks_.first_order_steps;
}

void CtuSolver::advance_first_order(double dt) {
  first_order_ = true;
  advance_once(0.5 * dt);
  advance_once(0.5 * dt);
  first_order_ = false;
}

void CtuSolver::advance_once(double dt) {
  fill_ghost_cells(geometry_, boundaries_, conserved_);  // step 1; step 3 is done by the tiles
  // Steps 4-10, tile by tile: tiles_x columns of tiles times `strips` rows of them.
  const GridGeometry& g = geometry_;
  const int threads = omp_get_max_threads();
  const int tiles_x = (g.nx + kTileColumns - 1) / kTileColumns;
  // One thread has no one to hand work to: one strip, no halo rows swept twice.
  const int tiles_per_thread = threads == 1 ? 1 : kTilesPerThread;
  const int strips = std::clamp((tiles_per_thread * threads + tiles_x - 1) / tiles_x, 1,
                                std::max(1, g.ny / kMinTileRows));
  const int tiles = tiles_x * strips;
  if (tile_rows_.size() < static_cast<std::size_t>(threads)) tile_rows_.resize(threads);
  std::int64_t traced_fallbacks = 0, corrected_fallbacks = 0;
#pragma omp parallel reduction(+ : traced_fallbacks, corrected_fallbacks)
  {
    ctu::TileRows rows(tile_rows_[static_cast<std::size_t>(omp_get_thread_num())], tile_columns(g),
                       g.ghost_cells);
#pragma omp for schedule(dynamic, 1)
    for (int t = 0; t < tiles; ++t) {
      const int tx = t % tiles_x, ty = t / tiles_x;
      const Tile tile{g.nx * tx / tiles_x, g.nx * (tx + 1) / tiles_x, g.ny * ty / strips,
                      g.ny * (ty + 1) / strips};
      sweep_tile(tile, dt, rows, traced_fallbacks, corrected_fallbacks);
    }
  }
  fallbacks_.traced_face_states += traced_fallbacks;
  fallbacks_.transverse_corrections += corrected_fallbacks;
  // The ghost cells keep the values filled at step 1, as if updated in place.
  copy_ghost_cells(g, conserved_, updated_);
  std::swap(conserved_, updated_);
}

// Steps 4-10 for one tile (see the top of the file for the order and the index ranges).
void CtuSolver::sweep_tile(const Tile& tile, double dt, ctu::TileRows& rows,
                           std::int64_t& traced_fallbacks, std::int64_t& corrected_fallbacks) {
  using ctu::TileRows;
  const GridGeometry& g = geometry_;
  const ConservedFields& u = conserved_;
  const std::ptrdiff_t sy = g.stride();        // rows of the grid's fields
  const std::ptrdiff_t cy = rows.cell_stride;  // rows of the tile's cell primitives
  const int w = tile.i_end - tile.i_begin, j0 = tile.j_begin, j1 = tile.j_end;
  const double gamma = gas_.gamma;
  const FluxRowFunction riemann = flux_row_function(params_.riemann);
  // The first-order fallback: a flattening coefficient of 0 removes every slope (the traced
  // states are the cell values) and a zero transverse weight every correction.
  const bool flatten = params_.flattening && !first_order_;
  const bool fourth_order = params_.limiter == SlopeLimiter::mc_fourth_order;
  const double viscosity = params_.artificial_viscosity;
  const FlatteningParams fp{params_.flattening_z0, params_.flattening_z1, params_.flattening_delta};

  // Row r of a grid field from the tile's first column: [i] is cell (i_begin + i, r).
  auto at = [&](const CellField& f, int r) { return f.data() + g.index(tile.i_begin, r); };
  auto at_mut = [&](CellField& f, int r) { return f.data() + g.index(tile.i_begin, r); };
  // Row r of the cell primitives, in the window of rows first .. first + 4 (rows r +- k are
  // then k * cy away).
  auto cells = [&](int first, int r) {
    const std::ptrdiff_t k = rows.cell_slot(first, r);
    return ctu::PrimitiveCells{rows.cells.density + k, rows.cells.velocity_x + k,
                               rows.cells.velocity_y + k, rows.cells.pressure + k};
  };
  // The primitives of row r along each axis in its face frame: x (rho, u, v, p), y (rho, v, u,
  // p), in the window of rows r - 1 .. r + 3.
  auto x_cells = [&](int r) {
    const ctu::PrimitiveCells c = cells(r - 1, r);
    return ctu::AxisCells{c.density, c.velocity_x, c.velocity_y, c.pressure, rows.sound_speed, 1};
  };
  auto y_cells = [&](int r) {
    const ctu::PrimitiveCells c = cells(r - 1, r);
    return ctu::AxisCells{c.density, c.velocity_y, c.velocity_x, c.pressure, rows.sound_speed, cy};
  };
  auto x_conserved = [&](int r) {
    return ctu::AxisConserved{at(u.density, r), at(u.momentum_x, r), at(u.momentum_y, r),
                              at(u.energy, r)};
  };
  auto y_conserved = [&](int r) {
    return ctu::AxisConserved{at(u.density, r), at(u.momentum_y, r), at(u.momentum_x, r),
                              at(u.energy, r)};
  };
  // Step 3 for row r of the tile: its primitives into both of its slots. Columns [-4, w + 4):
  // the x flattening of columns -2 and w + 1 reads the pressure two cells further out.
  auto compute_cells = [&](int r) {
    const std::ptrdiff_t slot = TileRows::ring_cells(r) * cy;
    const std::ptrdiff_t copy = slot + TileRows::kCellSlots * cy;
    const ctu::PrimitiveRows& c = rows.cells;
    ctu::primitive_row(
        x_conserved(r), gas_, -4, w + 4,
        {c.density + slot, c.velocity_x + slot, c.velocity_y + slot, c.pressure + slot},
        {c.density + copy, c.velocity_x + copy, c.velocity_y + copy, c.pressure + copy});
  };

  // Fallbacks are counted once per face state, as if the grid were swept whole: a tile counts
  // its own cells and faces, and the tiles on the grid's edges also the outermost ones.
  const int cells_begin = tile.i_begin == 0 ? -1 : 0;
  const int cells_end = tile.i_end == g.nx ? w + 1 : w;
  const int x_faces_end = tile.i_end == g.nx ? w + 1 : w;
  auto counts_row = [&](int r) {
    return (r >= j0 && r < j1) || (r == -1 && j0 == 0) || (r == g.ny && j1 == g.ny);
  };

  // Step 4a along y and the MC slopes along y (for the fourth-order limiter) of row r, which
  // read rows r - 2 .. r + 2.
  auto prepare_row_along_y = [&](int r) {
    const ctu::PrimitiveCells c = cells(r - 2, r);
    if (flatten) {
      ctu::flattening_1d_row(c.pressure, c.velocity_y, cy, fp, -1, w + 1,
                             rows.flattening_y[TileRows::ring3(r)]);
    }
    if (fourth_order) {
      ctu::mc_slope_row(c, cy, -1, w + 1, rows.mc_y[TileRows::ring3(r)]);
    }
  };
  if (!flatten) std::fill(rows.flattening - 1, rows.flattening + w + 1, first_order_ ? 0.0 : 1.0);
  for (int r = j0 - 4; r <= j0; ++r) compute_cells(r);
  prepare_row_along_y(j0 - 2);
  compute_cells(j0 + 1);
  prepare_row_along_y(j0 - 1);

  for (int r = j0 - 1; r <= j1; ++r) {
    const int now = TileRows::ring2(r), before = TileRows::ring2(r - 1);
    compute_cells(r + 3);  // row r reads rows r - 1 .. r + 3 (step 4a along y of row r + 1)
    prepare_row_along_y(r + 1);
    const ctu::PrimitiveCells here = cells(r - 1, r);
    ctu::sound_speed_row(here.density, here.pressure, gamma, -1, w + 1, rows.sound_speed);
    // Step 4a: xi of row r.
    if (flatten) {
      ctu::flattening_1d_row(here.pressure, here.velocity_x, 1, fp, -2, w + 2, rows.flattening_x);
      ctu::flattening_row(here.pressure, cy, rows.flattening_x,
                          rows.flattening_y[TileRows::ring3(r - 1)],
                          rows.flattening_y[TileRows::ring3(r)],
                          rows.flattening_y[TileRows::ring3(r + 1)], -1, w + 1, rows.flattening);
    }
    // Steps 4b-5: slopes and tracing of row r, along x then along y.
    ctu::TraceInputs along_x{x_cells(r), rows.flattening, {}, {}, dt / g.dx};
    ctu::TraceInputs along_y{y_cells(r), rows.flattening, {}, {}, dt / g.dy};
    if (fourth_order) {
      const ctu::PrimitiveRows& mx = rows.mc_x;
      ctu::mc_slope_row(here, 1, -2, w + 2, mx);
      const double* x_slopes[4] = {mx.density, mx.velocity_x, mx.velocity_y, mx.pressure};
      const ctu::PrimitiveRows& below = rows.mc_y[TileRows::ring3(r - 1)];
      const ctu::PrimitiveRows& above = rows.mc_y[TileRows::ring3(r + 1)];
      const double* below_slopes[4] = {below.density, below.velocity_y, below.velocity_x,
                                       below.pressure};
      const double* above_slopes[4] = {above.density, above.velocity_y, above.velocity_x,
                                       above.pressure};
      for (int v = 0; v < 4; ++v) {
        along_x.mc_minus[v] = x_slopes[v] - 1;
        along_x.mc_plus[v] = x_slopes[v] + 1;
        along_y.mc_minus[v] = below_slopes[v];
        along_y.mc_plus[v] = above_slopes[v];
      }
    }
    const int count_begin = counts_row(r) ? cells_begin : 0;
    const int count_end = counts_row(r) ? cells_end : 0;
    traced_fallbacks += ctu::trace_row(along_x, -1, w + 1, count_begin, count_end,
                                       rows.left_x[now].shifted(1), rows.right_x[now]);
    traced_fallbacks +=
        ctu::trace_row(along_y, -1, w + 1, count_begin, count_end, rows.top[now], rows.bottom);
    // Step 6: predictor fluxes of the x faces of row r.
    riemann(rows.left_x[now], rows.right_x[now], 0, w + 1, gamma, rows.predictor_x[now]);
    if (r < j0) continue;

    // Step 6: predictor fluxes of the y faces below row r.
    riemann(rows.top[before], rows.bottom, -1, w + 1, gamma, rows.predictor_y[now]);
    // Steps 7-9 for the y faces below row r: transverse correction by the x predictor fluxes of
    // the two rows, second solve, artificial viscosity.
    const double transverse = first_order_ ? 0.0 : 1.0;
    const double dt_over_2dx = transverse * dt / (2.0 * g.dx);
    const double dt_over_2dy = transverse * dt / (2.0 * g.dy);
    const int y_faces_end = r < j1 || j1 == g.ny ? w : 0;  // face row j1 belongs above
    corrected_fallbacks += ctu::corrected_row(rows.top[before], rows.predictor_x[before],
                                              rows.predictor_x[before].shifted(1), dt_over_2dx,
                                              gas_, 0, w, 0, y_faces_end, rows.corrected_left);
    corrected_fallbacks +=
        ctu::corrected_row(rows.bottom, rows.predictor_x[now], rows.predictor_x[now].shifted(1),
                           dt_over_2dx, gas_, 0, w, 0, y_faces_end, rows.corrected_right);
    riemann(rows.corrected_left, rows.corrected_right, 0, w, gamma, rows.flux_y[now]);
    if (viscosity > 0.0) {
      ctu::corner_divergence_row(here.velocity_x, here.velocity_y, cy, g.dx, g.dy, 0, w + 1,
                                 rows.corners[now]);
      ctu::add_viscosity_row(rows.flux_y[now], rows.corners[now], rows.corners[now] + 1,
                             y_conserved(r), sy, viscosity, g.dy, 0, w);
    }
    if (r == j0) continue;

    // Steps 7-9 for the x faces of row r - 1, corrected by the y predictor fluxes below and
    // above it, in the column of the cell each state was traced from.
    const int s = r - 1;
    corrected_fallbacks +=
        ctu::corrected_row(rows.left_x[before], rows.predictor_y[before].shifted(-1),
                           rows.predictor_y[now].shifted(-1), dt_over_2dy, gas_, 0, w + 1, 0,
                           x_faces_end, rows.corrected_left);
    corrected_fallbacks +=
        ctu::corrected_row(rows.right_x[before], rows.predictor_y[before], rows.predictor_y[now],
                           dt_over_2dy, gas_, 0, w + 1, 0, x_faces_end, rows.corrected_right);
    riemann(rows.corrected_left, rows.corrected_right, 0, w + 1, gamma, rows.flux_x);
    if (viscosity > 0.0) {
      ctu::add_viscosity_row(rows.flux_x, rows.corners[before], rows.corners[now], x_conserved(s),
                             1, viscosity, g.dx, 0, w + 1);
    }
    // Step 10: the conservative update of row r - 1.
    const ctu::ConservedRow updated{at_mut(updated_.density, s), at_mut(updated_.momentum_x, s),
                                    at_mut(updated_.momentum_y, s), at_mut(updated_.energy, s)};
    ctu::update_row(x_conserved(s), updated, rows.flux_x, rows.flux_y[before], rows.flux_y[now],
                    dt / g.dx, dt / g.dy, 0, w);
  }
}

}  // namespace blast
