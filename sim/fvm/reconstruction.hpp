// Piecewise-linear reconstruction pieces of the unsplit CTU scheme (Colella 1990), as pure
// functions on one cell's stencil: limited slopes, the flattening coefficient, and the
// characteristic tracing of face states to the half time step.
//
// References: Colella, J. Comput. Phys. 87 (1990) 171 ("CTU"); Colella & Woodward,
// J. Comput. Phys. 54 (1984) 174 (flattening, sec. 4; fourth-order slopes, eq. 1.7-1.8);
// ../shared/reference/fvm-scheme-notes.md for the formulas as Pyro2 uses them.
#pragma once

#include <algorithm>
#include <cmath>

#include "riemann/riemann_types.hpp"

namespace blast {

/// Monotonised-central slope: minmod-like choice of the centred difference and twice the one-sided
/// differences, zero at extrema (van Leer 1977).
[[nodiscard]] inline double mc_slope(double q_minus, double q, double q_plus) {
  const double delta_plus = q_plus - q;
  const double delta_minus = q - q_minus;
  if (delta_plus * delta_minus <= 0.0) return 0.0;
  const double centred = 0.5 * (q_plus - q_minus);
  const double limit = 2.0 * std::min(std::abs(delta_plus), std::abs(delta_minus));
  return std::copysign(std::min(std::abs(centred), limit), centred);
}

/// Fourth-order monotonised slope (Colella 1985; Colella & Woodward 1984 eq. 1.8):
/// (2/3) [(q+ - q-) - (mc+ + mc-) / 4], then limited like mc_slope. `mc_minus` and `mc_plus` are
/// the MC slopes of the two neighbours.
[[nodiscard]] inline double mc4_slope(double q_minus, double q, double q_plus, double mc_minus,
                                      double mc_plus) {
  const double delta_plus = q_plus - q;
  const double delta_minus = q - q_minus;
  if (delta_plus * delta_minus <= 0.0) return 0.0;
  const double fourth_order = (2.0 / 3.0) * ((q_plus - q_minus) - 0.25 * (mc_plus + mc_minus));
  const double limit = 2.0 * std::min(std::abs(delta_plus), std::abs(delta_minus));
  return std::copysign(std::min(std::abs(fourth_order), limit), fourth_order);
}

struct FlatteningParams {
  double z0 = 0.75;
  double z1 = 0.85;
  double delta = 0.33;
};

/// One-directional flattening coefficient of a cell (Colella & Woodward 1984, eqs. 4.1-4.3):
/// 1 (no flattening) away from strong shocks, falling to 0 where the pressure jump across the cell
/// is steep compared with the jump across the wider stencil and the flow compresses.
[[nodiscard]] inline double flattening_1d(double p_m2, double p_m1, double p_p1, double p_p2,
                                          double u_m1, double u_p1,
                                          const FlatteningParams& params) {
  const double jump = std::abs(p_p1 - p_m1);
  const double wide_jump = std::max(std::abs(p_p2 - p_m2), 1.0e-300);
  const double z = jump / wide_jump;
  const bool compressing = u_m1 - u_p1 > 0.0;
  const bool strong = jump / std::min(p_p1, p_m1) > params.delta;
  if (!(compressing && strong)) return 1.0;
  return std::clamp(1.0 - (z - params.z0) / (params.z1 - params.z0), 0.0, 1.0);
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
[[nodiscard]] inline TracedFaceStates trace_to_faces(const RiemannState& q, const RiemannState& slope,
                                                     double sound_speed, double dt_over_dx) {
  const double c = sound_speed;
  const double c2 = c * c;
  const double u = q.normal_velocity;
  // Eigenvalues of the primitive-variable Jacobian: u - c, u (entropy), u (shear), u + c.
  const double lambda[4] = {u - c, u, u, u + c};
  // Wave strengths beta_m = l_m . slope (left eigenvectors on (rho, u_n, u_t, p)).
  const double beta_acoustic_minus =
      -0.5 * q.density / c * slope.normal_velocity + 0.5 * slope.pressure / c2;
  const double beta_entropy = slope.density - slope.pressure / c2;
  const double beta_shear = slope.tangential_velocity;
  const double beta_acoustic_plus =
      0.5 * q.density / c * slope.normal_velocity + 0.5 * slope.pressure / c2;
  const double beta[4] = {beta_acoustic_minus, beta_entropy, beta_shear, beta_acoustic_plus};

  // Adds `amount` times the right eigenvector m to `state`.
  auto add_wave = [&](RiemannState& state, int m, double amount) {
    switch (m) {
      case 0:  // r = (1, -c/rho, 0, c^2)
        state.density += amount;
        state.normal_velocity -= amount * c / q.density;
        state.pressure += amount * c2;
        break;
      case 1:  // r = (1, 0, 0, 0)
        state.density += amount;
        break;
      case 2:  // r = (0, 0, 1, 0)
        state.tangential_velocity += amount;
        break;
      default:  // r = (1, c/rho, 0, c^2)
        state.density += amount;
        state.normal_velocity += amount * c / q.density;
        state.pressure += amount * c2;
        break;
    }
  };
  auto reference = [&](double factor) {
    return RiemannState{q.density + factor * slope.density,
                        q.normal_velocity + factor * slope.normal_velocity,
                        q.tangential_velocity + factor * slope.tangential_velocity,
                        q.pressure + factor * slope.pressure};
  };

  TracedFaceStates faces;
  // High face: reference wave u + c; add back the waves slower than it that still move right.
  const double lambda_max = std::max(lambda[3], 0.0);
  faces.high_face_left = reference(0.5 * (1.0 - dt_over_dx * lambda_max));
  for (int m = 0; m < 4; ++m) {
    if (lambda[m] >= 0.0) {
      add_wave(faces.high_face_left, m, 0.5 * dt_over_dx * (lambda[3] - lambda[m]) * beta[m]);
    }
  }
  // Low face: reference wave u - c; add back the waves that move left. A standing wave
  // (lambda = 0) is added back on both faces: it then gives exactly q -/+ slope / 2 on each, and
  // the tracing stays mirror-symmetric (Pyro2 takes lambda < 0 here, which is not).
  const double lambda_min = std::min(lambda[0], 0.0);
  faces.low_face_right = reference(-0.5 * (1.0 + dt_over_dx * lambda_min));
  for (int m = 0; m < 4; ++m) {
    if (lambda[m] <= 0.0) {
      add_wave(faces.low_face_right, m, 0.5 * dt_over_dx * (lambda[0] - lambda[m]) * beta[m]);
    }
  }
  return faces;
}

}  // namespace blast
