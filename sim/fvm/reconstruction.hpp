// Piecewise-linear reconstruction pieces of the unsplit CTU scheme (Colella 1990), as pure
// functions on one cell's stencil: limited slopes, the flattening coefficient, and the
// characteristic tracing of face states to the half time step.
//
// References: Colella, J. Comput. Phys. 87 (1990) 171 ("CTU"); Colella & Woodward,
// J. Comput. Phys. 54 (1984) 174 (flattening, sec. 4; fourth-order slopes, eq. 1.7-1.8);
// ../shared/reference/fvm-scheme-notes.md for the formulas as Pyro2 uses them.
//
// The sweeps call these in loops over a row of cells that must vectorise, so every choice here
// is a select (c ? a : b) on values computed on both sides, never an early return or a branch
// around arithmetic. A select does exactly the arithmetic the branch did, so results are the same
// bit for bit; a skipped term is skipped (x + 0.0 would turn -0.0 into +0.0). They are forced
// inline (BLAST_VECTOR_INLINE): a call left in such a loop runs once per cell, scalar.
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "riemann/riemann_types.hpp"

#define BLAST_VECTOR_INLINE [[gnu::always_inline]] inline

namespace blast {

/// std::min by value: the same result (b < a ? b : a), but nested calls on temporaries stay in
/// registers (std::min returns a reference, and a choice of references became a gather).
[[nodiscard]] BLAST_VECTOR_INLINE double min_value(double a, double b) {
  return b < a ? b : a;
}

/// Monotonised-central slope: minmod-like choice of the centred difference and twice the one-sided
/// differences, zero at extrema (van Leer 1977).
[[nodiscard]] BLAST_VECTOR_INLINE double mc_slope(double q_minus, double q, double q_plus) {
  const double delta_plus = q_plus - q;
  const double delta_minus = q - q_minus;
  const double centred = 0.5 * (q_plus - q_minus);
  const double limit = 2.0 * std::min(std::abs(delta_plus), std::abs(delta_minus));
  const double limited = std::copysign(std::min(std::abs(centred), limit), centred);
  return delta_plus * delta_minus <= 0.0 ? 0.0 : limited;
}

/// Fourth-order monotonised slope (Colella 1985; Colella & Woodward 1984 eq. 1.8):
/// (2/3) [(q+ - q-) - (mc+ + mc-) / 4], then limited like mc_slope. `mc_minus` and `mc_plus` are
/// the MC slopes of the two neighbours.
[[nodiscard]] BLAST_VECTOR_INLINE double mc4_slope(double q_minus, double q, double q_plus,
                                                   double mc_minus, double mc_plus) {
  const double delta_plus = q_plus - q;
  const double delta_minus = q - q_minus;
  const double fourth_order = (2.0 / 3.0) * ((q_plus - q_minus) - 0.25 * (mc_plus + mc_minus));
  const double limit = 2.0 * std::min(std::abs(delta_plus), std::abs(delta_minus));
  const double limited = std::copysign(std::min(std::abs(fourth_order), limit), fourth_order);
  return delta_plus * delta_minus <= 0.0 ? 0.0 : limited;
}

struct FlatteningParams {
  double z0 = 0.75;
  double z1 = 0.85;
  double delta = 0.33;
};

/// One-directional flattening coefficient of a cell (Colella & Woodward 1984, eqs. 4.1-4.3):
/// 1 (no flattening) away from strong shocks, falling to 0 where the pressure jump across the cell
/// is steep compared with the jump across the wider stencil and the flow compresses.
/// `inverse_z_range` is 1 / (z1 - z0), which a row computes once.
[[nodiscard]] BLAST_VECTOR_INLINE double flattening_1d(double p_m2, double p_m1, double p_p1,
                                                       double p_p2, double u_m1, double u_p1,
                                                       const FlatteningParams& params,
                                                       double inverse_z_range) {
  const double jump = std::abs(p_p1 - p_m1);
  const double wide_jump = std::max(std::abs(p_p2 - p_m2), 1.0e-300);
  const double z = jump / wide_jump;
  const bool compressing = u_m1 - u_p1 > 0.0;
  const bool strong = jump / std::min(p_p1, p_m1) > params.delta;
  const double flattened = std::clamp(1.0 - (z - params.z0) * inverse_z_range, 0.0, 1.0);
  return compressing & strong ? flattened : 1.0;
}

/// The one-directional coefficient of a cell's upstream neighbour, for the 2D coefficient
/// xi = min(xi_x, xi_x(upstream in x), xi_y, xi_y(upstream in y)). Upstream is the side of higher
/// pressure, the side the shock comes from; on a tie both neighbours count, so that mirrored flows
/// are flattened alike.
[[nodiscard]] BLAST_VECTOR_INLINE double upstream_flattening(double xi_minus, double xi_plus,
                                                             double p_minus, double p_plus) {
  const double tie = std::min(xi_plus, xi_minus);
  return p_plus > p_minus ? xi_plus : (p_minus > p_plus ? xi_minus : tie);
}

/// The two face states a cell contributes: the left state of its high face (i + 1/2) and the
/// right state of its low face (i - 1/2).
struct TracedFaceStates {
  RiemannState high_face_left;
  RiemannState low_face_right;
};

/// Characteristic tracing to the half time step (Colella 1990, sec. 2; notes "Characteristic
/// tracing"). `q` is the cell's primitive state in the face frame, `slope` its limited slopes,
/// `sound_speed` its c, `dt_over_dx` = dt / dx in the traced direction. Only waves moving toward
/// a face contribute to it; the fastest such wave is the reference.
[[nodiscard]] BLAST_VECTOR_INLINE TracedFaceStates trace_to_faces(const RiemannState& q,
                                                                  const RiemannState& slope,
                                                                  double sound_speed,
                                                                  double dt_over_dx) {
  const double c = sound_speed;
  const double c2 = c * c;
  const double u = q.normal_velocity;
  // Eigenvalues of the primitive-variable Jacobian: u - c, u (entropy), u (shear), u + c.
  const double lambda[4] = {u - c, u, u, u + c};
  // The three quotients the waves need, each divided once: divisions are the slowest part of
  // the row loop. (0.5 rho / c and 0.5 (dp / c^2) equal (-)0.5 rho / c and 0.5 dp / c^2 bit for
  // bit; amount c_over_rho rounds differently from (amount c) / rho, by an ulp or so.)
  const double half_rho_over_c = 0.5 * q.density / c;
  const double pressure_over_c2 = slope.pressure / c2;
  const double half_pressure_over_c2 = 0.5 * pressure_over_c2;
  const double c_over_rho = c / q.density;
  // Wave strengths beta_m = l_m . slope (left eigenvectors on (rho, u_n, u_t, p)).
  const double beta_acoustic_minus =
      -half_rho_over_c * slope.normal_velocity + half_pressure_over_c2;
  const double beta_entropy = slope.density - pressure_over_c2;
  const double beta_shear = slope.tangential_velocity;
  const double beta_acoustic_plus = half_rho_over_c * slope.normal_velocity + half_pressure_over_c2;
  const double beta[4] = {beta_acoustic_minus, beta_entropy, beta_shear, beta_acoustic_plus};

  // Starts from the reference state q + factor * slope and adds back amount_m times the right
  // eigenvector r_m of every wave m that moves toward the face (toward[m]), in the order m = 0..3:
  //   r_0 = (1, -c/rho, 0, c^2), r_1 = (1, 0, 0, 0), r_2 = (0, 0, 1, 0), r_3 = (1, c/rho, 0, c^2).
  auto face_state = [&]<bool kHigh>(std::bool_constant<kHigh>, double factor,
                                   double reference_speed, const bool toward[4]) {
    double amount[4];
    for (int m = 0; m < 4; ++m) {
      amount[m] = 0.5 * dt_over_dx * (reference_speed - lambda[m]) * beta[m];
    }
    RiemannState s{q.density + factor * slope.density,
                   q.normal_velocity + factor * slope.normal_velocity,
                   q.tangential_velocity + factor * slope.tangential_velocity,
                   q.pressure + factor * slope.pressure};
    if constexpr (kHigh) {  // wave 3 is the reference: reference_speed - lambda[3] = 0
      s.density = toward[0] ? s.density + amount[0] : s.density;
      s.normal_velocity =
          toward[0] ? s.normal_velocity - amount[0] * c_over_rho : s.normal_velocity;
      s.pressure = toward[0] ? s.pressure + amount[0] * c2 : s.pressure;
    }
    s.density = toward[1] ? s.density + amount[1] : s.density;
    s.tangential_velocity = toward[2] ? s.tangential_velocity + amount[2] : s.tangential_velocity;
    if constexpr (!kHigh) {  // wave 0 is the reference: reference_speed - lambda[0] = 0
      s.density = toward[3] ? s.density + amount[3] : s.density;
      s.normal_velocity =
          toward[3] ? s.normal_velocity + amount[3] * c_over_rho : s.normal_velocity;
      s.pressure = toward[3] ? s.pressure + amount[3] * c2 : s.pressure;
    }
    return s;
  };

  TracedFaceStates faces;
  // High face: reference wave u + c; add back the waves slower than it that still move right.
  const double lambda_max = std::max(lambda[3], 0.0);
  const bool toward_high[4] = {lambda[0] >= 0.0, lambda[1] >= 0.0, lambda[2] >= 0.0,
                               lambda[3] >= 0.0};
  faces.high_face_left =
      face_state(std::true_type{}, 0.5 * (1.0 - dt_over_dx * lambda_max), lambda[3], toward_high);
  // Low face: reference wave u - c; add back the waves that move left. A standing wave
  // (lambda = 0) is added back on both faces: it then gives exactly q -/+ slope / 2 on each, and
  // the tracing stays mirror-symmetric (Pyro2 takes lambda < 0 here, which is not).
  const double lambda_min = std::min(lambda[0], 0.0);
  const bool toward_low[4] = {lambda[0] <= 0.0, lambda[1] <= 0.0, lambda[2] <= 0.0,
                              lambda[3] <= 0.0};
  faces.low_face_right =
      face_state(std::false_type{}, -0.5 * (1.0 + dt_over_dx * lambda_min), lambda[0], toward_low);
  return faces;
}

}  // namespace blast
