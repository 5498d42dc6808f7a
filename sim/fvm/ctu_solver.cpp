// The unsplit CTU step; see ctu_solver.hpp. Step numbers refer to
// ../shared/reference/fvm-scheme-notes.md, "One step".
//
// Index ranges: with L = -ng and H = n + ng the full extent of an axis, each stage is computed on
// the widest range its stencil allows. With ng >= 4 the final fluxes of every interior face are
// available:
//   primitives        [L, H)
//   1D flattening     [L+2, H-2) along its axis (needs p at +-2)
//   2D flattening     [L+3, H-3) both axes (min with the upstream neighbour)
//   slopes, tracing   [L+3, H-3) both axes (fourth-order slopes use MC slopes at +-1)
//   predictor fluxes  faces [L+4, H-3) along the axis, cells [L+3, H-3) across it
//   corrected fluxes  interior faces only
#include "fvm/ctu_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "fvm/reconstruction.hpp"
#include "riemann/exact.hpp"
#include "riemann/hllc.hpp"

namespace blast {

void FaceStates::resize(std::size_t n) {
  density.assign(n, 0.0);
  normal_velocity.assign(n, 0.0);
  tangential_velocity.assign(n, 0.0);
  pressure.assign(n, 0.0);
}

void FaceFluxes::resize(std::size_t n) {
  mass.assign(n, 0.0);
  momentum_x.assign(n, 0.0);
  momentum_y.assign(n, 0.0);
  energy.assign(n, 0.0);
}

/// One direction of the grid: neighbours along it are `offset` apart in storage.
struct CtuSolver::Axis {
  bool is_x = true;
  std::ptrdiff_t offset = 1;
  double spacing = 1.0;
  int cells = 0;  ///< interior cells along the axis
  int cross_cells = 0;
  const CellField* normal_velocity = nullptr;
  const CellField* tangential_velocity = nullptr;
};

namespace {

/// Calls body(i, j, k) for every cell (i, j) of the ranges, k its storage index; rows in parallel.
template <class Body>
void for_cells(const GridGeometry& g, IndexRange range_i, IndexRange range_j, Body&& body) {
#pragma omp parallel for schedule(static)
  for (int j = range_j.begin; j < range_j.end; ++j) {
    const std::size_t row = g.index(0, j);
    for (int i = range_i.begin; i < range_i.end; ++i) {
      body(i, j, row + static_cast<std::size_t>(static_cast<std::ptrdiff_t>(i)));
    }
  }
}

/// The (i, j) ranges of an axis-oriented stage: `along` on the axis, `across` on the other.
struct Ranges {
  IndexRange i, j;
};
Ranges oriented(bool is_x, IndexRange along, IndexRange across) {
  return is_x ? Ranges{along, across} : Ranges{across, along};
}

RiemannState face_state(const FaceStates& faces, std::size_t k) {
  return {faces.density[k], faces.normal_velocity[k], faces.tangential_velocity[k],
          faces.pressure[k]};
}

void store_face_state(FaceStates& faces, std::size_t k, const RiemannState& s) {
  faces.density[k] = s.density;
  faces.normal_velocity[k] = s.normal_velocity;
  faces.tangential_velocity[k] = s.tangential_velocity;
  faces.pressure[k] = s.pressure;
}

/// Face-frame flux -> Cartesian components.
void store_flux(FaceFluxes& fluxes, std::size_t k, const RiemannFlux& f, bool is_x) {
  fluxes.mass[k] = f.mass;
  fluxes.momentum_x[k] = is_x ? f.normal_momentum : f.tangential_momentum;
  fluxes.momentum_y[k] = is_x ? f.tangential_momentum : f.normal_momentum;
  fluxes.energy[k] = f.energy;
}

bool physical(const RiemannState& s) {
  return s.density > 0.0 && s.pressure > 0.0 && std::isfinite(s.density) &&
         std::isfinite(s.pressure);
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
  riemann_flux_ = params_.riemann == RiemannSolverKind::exact ? &exact_flux : &hllc_flux;
  const std::size_t n = geometry_.size();
  conserved_.resize(n);
  primitives_.resize(n);
  if (params_.flattening) {
    flattening_.assign(n, 1.0);
    flattening_x_.assign(n, 1.0);
    flattening_y_.assign(n, 1.0);
  }
  for (FaceStates* f : {&slopes_x_, &slopes_y_, &left_x_, &right_x_, &left_y_, &right_y_}) {
    f->resize(n);
  }
  for (FaceFluxes* f : {&predictor_x_, &predictor_y_, &flux_x_, &flux_y_}) f->resize(n);
  if (params_.artificial_viscosity > 0.0) corner_divergence_.assign(n, 0.0);
}

std::size_t CtuSolver::memory_bytes(const GridGeometry& geometry, const FvmParams& params) {
  // conserved 4, primitives 5, slopes 8, traced face states 16, fluxes 16
  std::size_t arrays = 4 + 5 + 8 + 16 + 16;
  if (params.flattening) arrays += 3;
  if (params.artificial_viscosity > 0.0) arrays += 1;
  return arrays * geometry.size() * sizeof(double);
}

// Steps 1 and 3: ghost cells, then q = (rho, u, v, p) and c in every cell.
void CtuSolver::update_primitives() {
  fill_ghost_cells(geometry_, boundaries_, conserved_);
  const auto& u = conserved_;
  auto& q = primitives_;
  const double gamma = gas_.gamma;
  for_cells(geometry_, geometry_.with_ghosts_x(), geometry_.with_ghosts_y(),
            [&](int, int, std::size_t k) {
              const double density = u.density[k];
              const double velocity_x = u.momentum_x[k] / density;
              const double velocity_y = u.momentum_y[k] / density;
              const double kinetic =
                  0.5 * (u.momentum_x[k] * velocity_x + u.momentum_y[k] * velocity_y);
              const double pressure = (gamma - 1.0) * (u.energy[k] - kinetic);
              q.density[k] = density;
              q.velocity_x[k] = velocity_x;
              q.velocity_y[k] = velocity_y;
              q.pressure[k] = pressure;
              q.sound_speed[k] = std::sqrt(gamma * std::max(pressure, 0.0) / density);
            });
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

// Step 4a: the flattening coefficient xi (notes, "Flattening").
void CtuSolver::compute_flattening() {
  const GridGeometry& g = geometry_;
  const auto& q = primitives_;
  const FlatteningParams fp{params_.flattening_z0, params_.flattening_z1,
                            params_.flattening_delta};
  const int ng = g.ghost_cells;
  auto flatten_axis = [&](std::ptrdiff_t s, const CellField& velocity, CellField& out,
                          Ranges r) {
    for_cells(g, r.i, r.j, [&](int, int, std::size_t k) {
      out[k] = flattening_1d(q.pressure[k - 2 * s], q.pressure[k - s], q.pressure[k + s],
                             q.pressure[k + 2 * s], velocity[k - s], velocity[k + s], fp);
    });
  };
  const IndexRange all_x = g.with_ghosts_x(), all_y = g.with_ghosts_y();
  flatten_axis(1, q.velocity_x, flattening_x_, {{2 - ng, g.nx + ng - 2}, all_y});
  flatten_axis(g.stride(), q.velocity_y, flattening_y_, {all_x, {2 - ng, g.ny + ng - 2}});
  // xi = min(xi_x(i), xi_x(upstream in x), xi_y(j), xi_y(upstream in y)); upstream is the side
  // of higher pressure, the side the shock comes from. On a tie both neighbours count, so that
  // mirrored flows are flattened alike.
  const std::ptrdiff_t sy = g.stride();
  auto upstream = [&](const CellField& xi, std::size_t k, std::ptrdiff_t s) {
    const double high = q.pressure[k + s], low = q.pressure[k - s];
    if (high > low) return xi[k + s];
    if (low > high) return xi[k - s];
    return std::min(xi[k + s], xi[k - s]);
  };
  for_cells(g, {3 - ng, g.nx + ng - 3}, {3 - ng, g.ny + ng - 3}, [&](int, int, std::size_t k) {
    flattening_[k] = std::min(std::min(flattening_x_[k], upstream(flattening_x_, k, 1)),
                              std::min(flattening_y_[k], upstream(flattening_y_, k, sy)));
  });
}

// Step 4b: limited primitive-variable slopes along one axis, times xi.
void CtuSolver::compute_slopes(const Axis& axis, FaceStates& slopes) {
  const GridGeometry& g = geometry_;
  const auto& q = primitives_;
  const int ng = g.ghost_cells;
  const std::ptrdiff_t s = axis.offset;
  const CellField& un = *axis.normal_velocity;
  const CellField& ut = *axis.tangential_velocity;
  const bool fourth_order = params_.limiter == SlopeLimiter::mc_fourth_order;
  const bool flatten = params_.flattening;
  auto slope_of = [&](const CellField& f, std::size_t k) {
    if (!fourth_order) return mc_slope(f[k - s], f[k], f[k + s]);
    const double mc_minus = mc_slope(f[k - 2 * s], f[k - s], f[k]);
    const double mc_plus = mc_slope(f[k], f[k + s], f[k + 2 * s]);
    return mc4_slope(f[k - s], f[k], f[k + s], mc_minus, mc_plus);
  };
  const Ranges r = oriented(axis.is_x, {3 - ng, axis.cells + ng - 3},
                            {3 - ng, axis.cross_cells + ng - 3});
  for_cells(g, r.i, r.j, [&](int, int, std::size_t k) {
    const double xi = flatten ? flattening_[k] : 1.0;
    slopes.density[k] = xi * slope_of(q.density, k);
    slopes.normal_velocity[k] = xi * slope_of(un, k);
    slopes.tangential_velocity[k] = xi * slope_of(ut, k);
    slopes.pressure[k] = xi * slope_of(q.pressure, k);
  });
}

// Step 5: characteristic tracing. Cell k gives the right state of its low face (face k) and the
// left state of its high face (face k + offset). A non-physical traced state falls back to the
// cell's own state (first order), counted.
void CtuSolver::trace(const Axis& axis, const FaceStates& slopes, double dt, FaceStates& left,
                      FaceStates& right) {
  const GridGeometry& g = geometry_;
  const auto& q = primitives_;
  const int ng = g.ghost_cells;
  const std::ptrdiff_t s = axis.offset;
  const double dt_over_dx = dt / axis.spacing;
  const Ranges r = oriented(axis.is_x, {3 - ng, axis.cells + ng - 3},
                            {3 - ng, axis.cross_cells + ng - 3});
  std::int64_t fallbacks = 0;
  // Rows are independent except that cell k writes face k + s, which cell k + s does not write
  // (it writes the other side); so the parallel loop has no races.
  for_cells(g, r.i, r.j, [&](int, int, std::size_t k) {
    const RiemannState cell{q.density[k], (*axis.normal_velocity)[k],
                            (*axis.tangential_velocity)[k], q.pressure[k]};
    TracedFaceStates traced =
        trace_to_faces(cell, face_state(slopes, k), q.sound_speed[k], dt_over_dx);
    if (!physical(traced.high_face_left)) {
      traced.high_face_left = cell;
#pragma omp atomic
      ++fallbacks;
    }
    if (!physical(traced.low_face_right)) {
      traced.low_face_right = cell;
#pragma omp atomic
      ++fallbacks;
    }
    store_face_state(left, k + s, traced.high_face_left);
    store_face_state(right, k, traced.low_face_right);
  });
  fallbacks_.traced_face_states += fallbacks;
}

// Step 6: Riemann problems on the normal-only traced states.
void CtuSolver::solve_predictor_fluxes(const Axis& axis, const FaceStates& left,
                                       const FaceStates& right, FaceFluxes& fluxes) {
  const GridGeometry& g = geometry_;
  const int ng = g.ghost_cells;
  const double gamma = gas_.gamma;
  const Ranges r = oriented(axis.is_x, {4 - ng, axis.cells + ng - 3},
                            {3 - ng, axis.cross_cells + ng - 3});
  for_cells(g, r.i, r.j, [&](int, int, std::size_t k) {
    store_flux(fluxes, k, riemann_flux_(face_state(left, k), face_state(right, k), gamma),
               axis.is_x);
  });
}

// Step 9a: velocity divergence at the corners (i-1/2, j-1/2), two-cell averages
// (Colella & Woodward 1984, eq. 4.5).
void CtuSolver::compute_corner_divergence() {
  const GridGeometry& g = geometry_;
  const auto& q = primitives_;
  const std::ptrdiff_t sy = g.stride();
  for_cells(g, {0, g.nx + 1}, {0, g.ny + 1}, [&](int, int, std::size_t k) {
    const CellField& u = q.velocity_x;
    const CellField& v = q.velocity_y;
    const double du_dx = 0.5 * ((u[k] - u[k - 1]) + (u[k - sy] - u[k - sy - 1])) / g.dx;
    const double dv_dy = 0.5 * ((v[k] - v[k - sy]) + (v[k - 1] - v[k - 1 - sy])) / g.dy;
    corner_divergence_[k] = du_dx + dv_dy;
  });
}

// Steps 7-9: transverse flux corrections of the face states in conservative form, the second
// Riemann solve, and artificial viscosity. Face (i, j) of x lies between cells k - 1 (left) and
// k (right); the transverse fluxes come from the predictor fluxes of the other axis.
void CtuSolver::solve_corrected_fluxes(const Axis& axis, double dt) {
  const GridGeometry& g = geometry_;
  const double gamma = gas_.gamma;
  const std::ptrdiff_t s = axis.offset;                        // along the axis
  const std::ptrdiff_t t = axis.is_x ? g.stride() : 1;         // across the axis
  const double dt_over_2d_across = dt / (2.0 * (axis.is_x ? g.dy : g.dx));
  const FaceStates& left = axis.is_x ? left_x_ : left_y_;
  const FaceStates& right = axis.is_x ? right_x_ : right_y_;
  const FaceFluxes& across = axis.is_x ? predictor_y_ : predictor_x_;
  FaceFluxes& out = axis.is_x ? flux_x_ : flux_y_;
  const double viscosity = params_.artificial_viscosity;
  const auto& u = conserved_;

  // Converts a face-frame primitive state to Cartesian conserved, subtracts the transverse flux
  // difference of the cell it came from (whose across-faces are `cell` and `cell + t`), and
  // converts back to the face frame.
  auto corrected = [&](const RiemannState& traced, std::size_t cell,
                       std::int64_t& fallbacks) -> RiemannState {
    const double vx = axis.is_x ? traced.normal_velocity : traced.tangential_velocity;
    const double vy = axis.is_x ? traced.tangential_velocity : traced.normal_velocity;
    Conserved c = gas_.to_conserved({traced.density, vx, vy, traced.pressure});
    c.density -= dt_over_2d_across * (across.mass[cell + t] - across.mass[cell]);
    c.momentum_x -= dt_over_2d_across * (across.momentum_x[cell + t] - across.momentum_x[cell]);
    c.momentum_y -= dt_over_2d_across * (across.momentum_y[cell + t] - across.momentum_y[cell]);
    c.energy -= dt_over_2d_across * (across.energy[cell + t] - across.energy[cell]);
    const Primitive p = gas_.to_primitive(c);
    const RiemannState result{p.density, axis.is_x ? p.velocity_x : p.velocity_y,
                              axis.is_x ? p.velocity_y : p.velocity_x, p.pressure};
    if (physical(result)) return result;
    ++fallbacks;
    return traced;
  };

  const Ranges r = oriented(axis.is_x, {0, axis.cells + 1}, {0, axis.cross_cells});
  std::int64_t fallbacks = 0;
#pragma omp parallel for schedule(static) reduction(+ : fallbacks)
  for (int j = r.j.begin; j < r.j.end; ++j) {
    for (int i = r.i.begin; i < r.i.end; ++i) {
      const std::size_t k = g.index(i, j);
      const RiemannState state_left = corrected(face_state(left, k), k - s, fallbacks);
      const RiemannState state_right = corrected(face_state(right, k), k, fallbacks);
      store_flux(out, k, riemann_flux_(state_left, state_right, gamma), axis.is_x);
      if (viscosity > 0.0) {
        // Face divergence: mean of the face's two corners; nu = cvisc max(-div dx, 0)
        // (Colella & Woodward 1984 eq. 4.5), added as a diffusive flux of every component.
        const double divergence = 0.5 * (corner_divergence_[k] + corner_divergence_[k + t]);
        const double nu = viscosity * std::max(-divergence * axis.spacing, 0.0);
        out.mass[k] += nu * (u.density[k - s] - u.density[k]);
        out.momentum_x[k] += nu * (u.momentum_x[k - s] - u.momentum_x[k]);
        out.momentum_y[k] += nu * (u.momentum_y[k - s] - u.momentum_y[k]);
        out.energy[k] += nu * (u.energy[k - s] - u.energy[k]);
      }
    }
  }
  fallbacks_.transverse_corrections += fallbacks;
}

// Step 10: conservative update of the interior cells.
void CtuSolver::apply_update(double dt) {
  const GridGeometry& g = geometry_;
  const double dt_dx = dt / g.dx, dt_dy = dt / g.dy;
  const std::ptrdiff_t sy = g.stride();
  auto update = [&](CellField& field, const CellField& fx, const CellField& fy) {
    for_cells(g, geometry_.interior_x(), geometry_.interior_y(), [&](int, int, std::size_t k) {
      field[k] += dt_dx * (fx[k] - fx[k + 1]) + dt_dy * (fy[k] - fy[k + sy]);
    });
  };
  update(conserved_.density, flux_x_.mass, flux_y_.mass);
  update(conserved_.momentum_x, flux_x_.momentum_x, flux_y_.momentum_x);
  update(conserved_.momentum_y, flux_x_.momentum_y, flux_y_.momentum_y);
  update(conserved_.energy, flux_x_.energy, flux_y_.energy);
}

void CtuSolver::advance(double dt) {
  update_primitives();
  const Axis x_axis{true, 1, geometry_.dx, geometry_.nx, geometry_.ny, &primitives_.velocity_x,
                    &primitives_.velocity_y};
  const Axis y_axis{false, geometry_.stride(), geometry_.dy, geometry_.ny, geometry_.nx,
                    &primitives_.velocity_y, &primitives_.velocity_x};
  if (params_.flattening) compute_flattening();
  compute_slopes(x_axis, slopes_x_);
  compute_slopes(y_axis, slopes_y_);
  trace(x_axis, slopes_x_, dt, left_x_, right_x_);
  trace(y_axis, slopes_y_, dt, left_y_, right_y_);
  solve_predictor_fluxes(x_axis, left_x_, right_x_, predictor_x_);
  solve_predictor_fluxes(y_axis, left_y_, right_y_, predictor_y_);
  if (params_.artificial_viscosity > 0.0) compute_corner_divergence();
  solve_corrected_fluxes(x_axis, dt);
  solve_corrected_fluxes(y_axis, dt);
  apply_update(dt);
}

}  // namespace blast
