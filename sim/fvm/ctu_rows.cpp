// Row kernels of the CTU step; see ctu_rows.hpp.
//
// What keeps these loops vectorised (check with -fopt-info-vec after a change):
// - `omp simd` on every loop: the rows it reads and writes never overlap, which GCC cannot prove
//   for this many pointers;
// - branch-free per-cell code (reconstruction.hpp), selects on values computed on both sides;
// - row views (structs of pointers) copied into locals before the loop: through a reference GCC
//   reloads their pointers every iteration and turns every access into a gather or scatter;
// - no 32-bit integers in a loop of doubles (counts are std::int64_t): the vectoriser sizes its
//   factor by the narrowest type, and 16 lanes of doubles take two registers per value and
//   spill (check with -fdump-tree-vect-details, "vectorization factor");
// - min_value rather than nested std::min (reconstruction.hpp);
// - -fno-math-errno (BLAST_OPT_FLAGS, the top CMakeLists.txt), without which no sqrt vectorises.
#include "fvm/ctu_rows.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <type_traits>

namespace blast::ctu {
namespace {

/// A state the Riemann solvers can take: positive, finite density and pressure.
bool physical(const RiemannState& s) {
  return (s.density > 0.0) & (s.pressure > 0.0) & std::isfinite(s.density) &
         std::isfinite(s.pressure);
}

/// `ok ? a : b` per component, so that the choice of a whole state stays a select.
RiemannState choose(bool ok, const RiemannState& a, const RiemannState& b) {
  return {ok ? a.density : b.density, ok ? a.normal_velocity : b.normal_velocity,
          ok ? a.tangential_velocity : b.tangential_velocity, ok ? a.pressure : b.pressure};
}

/// Runs `kernel(begin, end, counted)` on [begin, end) split into the counted part
/// [count_begin, count_end) and the rest (a cell or two at a tile's edges), so that the hot loop
/// does not carry an index test. Returns the fallbacks counted.
template <class Kernel>
std::int64_t split_by_count(int begin, int end, int count_begin, int count_end, Kernel&& kernel) {
  count_begin = std::clamp(count_begin, begin, end);
  count_end = std::clamp(count_end, count_begin, end);
  kernel(begin, count_begin, std::false_type{});
  kernel(count_end, end, std::false_type{});
  return kernel(count_begin, count_end, std::true_type{});
}

/// Steps 4b-5 on [begin, end); the views come by value (see the top of the file).
template <bool kFourthOrder, bool kCounted>
std::int64_t trace_row_with(const TraceInputs in, int begin, int end,
                            const FaceStateRow high_face_left, const FaceStateRow low_face_right) {
  const AxisCells q = in.cells;
  const std::ptrdiff_t s = q.offset;
  const double* const fields[4] = {q.density, q.normal_velocity, q.tangential_velocity, q.pressure};
  std::int64_t fallbacks = 0;
#pragma omp simd reduction(+ : fallbacks)
  for (int i = begin; i < end; ++i) {
    // Step 4b: slopes of (rho, u_n, u_t, p), each limited on its own, times xi.
    double slope[4];
    for (int v = 0; v < 4; ++v) {
      const double* f = fields[v];
      const double limited =
          kFourthOrder ? mc4_slope(f[i - s], f[i], f[i + s], in.mc_minus[v][i], in.mc_plus[v][i])
                       : mc_slope(f[i - s], f[i], f[i + s]);
      slope[v] = in.flattening[i] * limited;
    }
    // Step 5: characteristic tracing to the half time step; first order where it fails.
    const RiemannState cell{q.density[i], q.normal_velocity[i], q.tangential_velocity[i],
                            q.pressure[i]};
    const TracedFaceStates traced = trace_to_faces(cell, {slope[0], slope[1], slope[2], slope[3]},
                                                   q.sound_speed[i], in.dt_over_dx);
    const bool high_ok = physical(traced.high_face_left);
    const bool low_ok = physical(traced.low_face_right);
    high_face_left.set(i, choose(high_ok, traced.high_face_left, cell));
    low_face_right.set(i, choose(low_ok, traced.low_face_right, cell));
    if constexpr (kCounted) {
      fallbacks += static_cast<std::int64_t>(!high_ok) + static_cast<std::int64_t>(!low_ok);
    }
  }
  return fallbacks;
}

/// Step 7 on [begin, end).
template <bool kCounted>
std::int64_t corrected_row_with(const FaceStateRow traced, const FaceFluxRow across_low,
                                const FaceFluxRow across_high, double dt_over_2d_across,
                                const IdealGas gas, int begin, int end, const FaceStateRow out) {
  const double h = dt_over_2d_across;
  const double gamma_minus_1 = gas.gamma - 1.0;
  const double inverse_gamma_minus_1 = 1.0 / gamma_minus_1;
  std::int64_t fallbacks = 0;
#pragma omp simd reduction(+ : fallbacks)
  for (int i = begin; i < end; ++i) {
    // Step 7 in the face frame: the x slots of Primitive and Conserved hold the normal, the y
    // slots the tangential components. The other axis's normal momentum flux is this face's
    // tangential one and vice versa. IdealGas::to_conserved and to_primitive, with one division
    // (1 / rho) instead of three: divisions bound this loop.
    const RiemannState state = traced.at(i);
    const double kinetic = 0.5 * state.density *
                           (state.normal_velocity * state.normal_velocity +
                            state.tangential_velocity * state.tangential_velocity);
    const double density = state.density - h * (across_high.mass[i] - across_low.mass[i]);
    const double normal_momentum =
        state.density * state.normal_velocity -
        h * (across_high.tangential_momentum[i] - across_low.tangential_momentum[i]);
    const double tangential_momentum =
        state.density * state.tangential_velocity -
        h * (across_high.normal_momentum[i] - across_low.normal_momentum[i]);
    const double energy = (state.pressure * inverse_gamma_minus_1 + kinetic) -
                          h * (across_high.energy[i] - across_low.energy[i]);
    const double inverse_density = 1.0 / density;
    const double normal_velocity = normal_momentum * inverse_density;
    const double tangential_velocity = tangential_momentum * inverse_density;
    const double corrected_kinetic =
        0.5 * (normal_momentum * normal_velocity + tangential_momentum * tangential_velocity);
    const RiemannState result{density, normal_velocity, tangential_velocity,
                              gamma_minus_1 * (energy - corrected_kinetic)};
    const bool ok = physical(result);
    out.set(i, choose(ok, result, state));
    if constexpr (kCounted) fallbacks += static_cast<std::int64_t>(!ok);
  }
  return fallbacks;
}

}  // namespace

void flattening_1d_row(const double* pressure, const double* normal_velocity, std::ptrdiff_t offset,
                       const FlatteningParams& params, int begin, int end, double* out) {
  const double* p = pressure;
  const double* u = normal_velocity;
  const std::ptrdiff_t s = offset;
  const FlatteningParams fp = params;
  const double inverse_z_range = 1.0 / (fp.z1 - fp.z0);
#pragma omp simd
  for (int i = begin; i < end; ++i) {
    out[i] = flattening_1d(p[i - 2 * s], p[i - s], p[i + s], p[i + 2 * s], u[i - s], u[i + s], fp,
                           inverse_z_range);
  }
}

void flattening_row(const double* pressure, std::ptrdiff_t stride, const double* xi_x,
                    const double* xi_y_below, const double* xi_y, const double* xi_y_above,
                    int begin, int end, double* out) {
  const double* p = pressure;
  const double* p_below = pressure - stride;
  const double* p_above = pressure + stride;
#pragma omp simd
  for (int i = begin; i < end; ++i) {
    const double upstream_x = upstream_flattening(xi_x[i - 1], xi_x[i + 1], p[i - 1], p[i + 1]);
    const double upstream_y =
        upstream_flattening(xi_y_below[i], xi_y_above[i], p_below[i], p_above[i]);
    // min_value, not std::min: nested std::min of temporaries selects between their
    // addresses, and GCC then spills the vectors to the stack and gathers them back.
    out[i] = min_value(min_value(xi_x[i], upstream_x), min_value(xi_y[i], upstream_y));
  }
}

void mc_slope_row(const PrimitiveCells& cells, std::ptrdiff_t offset, int begin, int end,
                  const PrimitiveRows& out_rows) {
  const PrimitiveCells q = cells;  // local copies of the views (see the top of the file)
  const PrimitiveRows out = out_rows;
  const std::ptrdiff_t s = offset;
#pragma omp simd
  for (int i = begin; i < end; ++i) {
    out.density[i] = mc_slope(q.density[i - s], q.density[i], q.density[i + s]);
    out.velocity_x[i] = mc_slope(q.velocity_x[i - s], q.velocity_x[i], q.velocity_x[i + s]);
    out.velocity_y[i] = mc_slope(q.velocity_y[i - s], q.velocity_y[i], q.velocity_y[i + s]);
    out.pressure[i] = mc_slope(q.pressure[i - s], q.pressure[i], q.pressure[i + s]);
  }
}

std::int64_t trace_row(const TraceInputs& in, int begin, int end, int count_begin, int count_end,
                       const FaceStateRow& high_face_left, const FaceStateRow& low_face_right) {
  const bool fourth_order = in.mc_minus[0] != nullptr;
  return split_by_count(begin, end, count_begin, count_end, [&](int b, int e, auto counted) {
    constexpr bool kCounted = decltype(counted)::value;
    return fourth_order ? trace_row_with<true, kCounted>(in, b, e, high_face_left, low_face_right)
                        : trace_row_with<false, kCounted>(in, b, e, high_face_left, low_face_right);
  });
}

void corner_divergence_row(const double* velocity_x, const double* velocity_y,
                           std::ptrdiff_t stride, double dx, double dy, int begin, int end,
                           double* out) {
  const double* u = velocity_x;
  const double* v = velocity_y;
  const std::ptrdiff_t sy = stride;
  const double half_over_dx = 0.5 / dx, half_over_dy = 0.5 / dy;  // no division per cell
#pragma omp simd
  for (int i = begin; i < end; ++i) {
    const double du_dx = half_over_dx * ((u[i] - u[i - 1]) + (u[i - sy] - u[i - sy - 1]));
    const double dv_dy = half_over_dy * ((v[i] - v[i - sy]) + (v[i - 1] - v[i - 1 - sy]));
    out[i] = du_dx + dv_dy;
  }
}

std::int64_t corrected_row(const FaceStateRow& traced, const FaceFluxRow& across_low,
                           const FaceFluxRow& across_high, double dt_over_2d_across,
                           const IdealGas& gas, int begin, int end, int count_begin, int count_end,
                           const FaceStateRow& out) {
  return split_by_count(begin, end, count_begin, count_end, [&](int b, int e, auto counted) {
    return corrected_row_with<decltype(counted)::value>(traced, across_low, across_high,
                                                        dt_over_2d_across, gas, b, e, out);
  });
}

void add_viscosity_row(const FaceFluxRow& flux_row, const double* corner_a, const double* corner_b,
                       const AxisConserved& cells_row, std::ptrdiff_t offset, double viscosity,
                       double spacing, int begin, int end) {
  const FaceFluxRow flux = flux_row;  // local copies of the views
  const AxisConserved cells = cells_row;
  const std::ptrdiff_t s = offset;
#pragma omp simd
  for (int i = begin; i < end; ++i) {
    // Face divergence: mean of the face's two corners; nu = cvisc max(-div dx, 0)
    // (Colella & Woodward 1984 eq. 4.5), added as a diffusive flux of every component.
    const double divergence = 0.5 * (corner_a[i] + corner_b[i]);
    const double nu = viscosity * std::max(-divergence * spacing, 0.0);
    flux.mass[i] += nu * (cells.density[i - s] - cells.density[i]);
    flux.normal_momentum[i] += nu * (cells.normal_momentum[i - s] - cells.normal_momentum[i]);
    flux.tangential_momentum[i] +=
        nu * (cells.tangential_momentum[i - s] - cells.tangential_momentum[i]);
    flux.energy[i] += nu * (cells.energy[i - s] - cells.energy[i]);
  }
}

void primitive_row(const AxisConserved& cells_row, const IdealGas& gas, int begin, int end,
                   const PrimitiveRows& out_row, const PrimitiveRows& copy_row) {
  const AxisConserved u = cells_row;  // local copies of the views
  const PrimitiveRows out = out_row, copy = copy_row;
  const IdealGas eos = gas;
#pragma omp simd
  for (int i = begin; i < end; ++i) {
    const Primitive q = eos.to_primitive(
        {u.density[i], u.normal_momentum[i], u.tangential_momentum[i], u.energy[i]});
    out.density[i] = copy.density[i] = q.density;
    out.velocity_x[i] = copy.velocity_x[i] = q.velocity_x;
    out.velocity_y[i] = copy.velocity_y[i] = q.velocity_y;
    out.pressure[i] = copy.pressure[i] = q.pressure;
  }
}

void sound_speed_row(const double* density, const double* pressure, double gamma, int begin,
                     int end, double* out) {
#pragma omp simd
  for (int i = begin; i < end; ++i) out[i] = cell_sound_speed(density[i], pressure[i], gamma);
}

void update_row(const AxisConserved& old_row, const ConservedRow& updated_row,
                const FaceFluxRow& flux_x_row, const FaceFluxRow& flux_y_below_row,
                const FaceFluxRow& flux_y_above_row, double dt_dx, double dt_dy, int begin,
                int end) {
  const AxisConserved u = old_row;  // local copies of the views
  const ConservedRow out = updated_row;
  const FaceFluxRow fx = flux_x_row, below = flux_y_below_row, above = flux_y_above_row;
  // The x faces' normal momentum flux is that of momentum_x, the y faces' that of momentum_y.
  auto updated = [&](double old, double x_low, double x_high, double y_low, double y_high) {
    return old + (dt_dx * (x_low - x_high) + dt_dy * (y_low - y_high));
  };
#pragma omp simd
  for (int i = begin; i < end; ++i) {
    out.density[i] =
        updated(u.density[i], fx.mass[i], fx.mass[i + 1], below.mass[i], above.mass[i]);
    out.momentum_x[i] =
        updated(u.normal_momentum[i], fx.normal_momentum[i], fx.normal_momentum[i + 1],
                below.tangential_momentum[i], above.tangential_momentum[i]);
    out.momentum_y[i] =
        updated(u.tangential_momentum[i], fx.tangential_momentum[i], fx.tangential_momentum[i + 1],
                below.normal_momentum[i], above.normal_momentum[i]);
    out.energy[i] =
        updated(u.energy[i], fx.energy[i], fx.energy[i + 1], below.energy[i], above.energy[i]);
  }
}

// ---------------------------------------------------------------------------------------------
// The tile's rows.

namespace {

constexpr int kRowsPerTile = 2 * TileRows::kCellSlots * 4 + 1 + 3 + 1 + 1 + 4 + 3 * 4 + 2 * 4 +
                             2 * 4 + 2 * 4 + 4 + 2 * 4 + 2 * 4 + 2 * 4 + 4 + 2 + 2 * 4;

/// Doubles per row: the cells plus ghosts on each side, rounded up to a cache line.
std::size_t row_length(int width, int ghost) {
  return (static_cast<std::size_t>(width + 2 * ghost) + 7) / 8 * 8;
}

}  // namespace

std::size_t TileRows::storage_size(int width, int ghost) {
  return kRowsPerTile * row_length(width, ghost);
}

TileRows::TileRows(std::vector<double>& storage, int width, int ghost) {
  const std::size_t length = row_length(width, ghost);
  if (storage.size() < storage_size(width, ghost)) storage.resize(storage_size(width, ghost));
  std::size_t next = 0;
  auto take = [&]() { return storage.data() + (next++) * length + ghost; };
  auto take_primitive = [&]() { return PrimitiveRows{take(), take(), take(), take()}; };
  auto take_states = [&]() { return FaceStateRow{take(), take(), take(), take()}; };
  auto take_fluxes = [&]() { return FaceFluxRow{take(), take(), take(), take()}; };
  // The cell slots: 2 * kCellSlots consecutive rows per variable.
  double** cell_fields[4] = {&cells.density, &cells.velocity_x, &cells.velocity_y, &cells.pressure};
  for (double** field : cell_fields) {
    *field = take();
    for (int k = 1; k < 2 * kCellSlots; ++k) take();
  }
  cell_stride = static_cast<std::ptrdiff_t>(length);
  sound_speed = take();
  for (double*& r : flattening_y) r = take();
  flattening_x = take();
  flattening = take();
  mc_x = take_primitive();
  for (PrimitiveRows& r : mc_y) r = take_primitive();
  for (int k = 0; k < 2; ++k) {
    left_x[k] = take_states();
    right_x[k] = take_states();
    top[k] = take_states();
    predictor_x[k] = take_fluxes();
    predictor_y[k] = take_fluxes();
    flux_y[k] = take_fluxes();
    corners[k] = take();
  }
  bottom = take_states();
  flux_x = take_fluxes();
  corrected_left = take_states();
  corrected_right = take_states();
  assert(next == kRowsPerTile);
}

}  // namespace blast::ctu
