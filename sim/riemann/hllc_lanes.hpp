// The common case of hllc.cpp's HLLC solver, as functions of plain scalars that vectorise in a
// SIMD loop over many problems (the FVM's rows of faces, fvm/riemann_rows.cpp; GSPH's batches of
// pairs, sph/gsph_forces.cpp): the PVRS star-pressure estimate (Toro eq. 9.20) where hllc.cpp
// trusts it, the pressure-based wave speeds (eqs. 10.59-10.61) where they come out ordered, and
// the contact speed (eq. 10.37). Problems outside that case are flagged (`defer`) for hllc.cpp
// itself. Operation for operation as hllc.cpp, so the results are its bits (`fvm_bit_check
// hllc` and tests/riemann check it). Written with selects instead of branches: compile the
// callers with -fno-math-errno (and -fno-trapping-math) so that GCC vectorises the square roots
// and divisions.
#pragma once

#include <algorithm>
#include <cmath>

namespace blast::hllc_lanes {

/// Sound speed of one side, as hllc.cpp's make_side: sqrt(gamma p) / sqrt(rho), no overflow for
/// tiny densities. Computed on both sides of the choice: GCC does not move a sqrt or a division
/// under a condition into a vector loop (it might trap), so the choice is a select of values.
[[gnu::always_inline]] inline double sound_speed(double density, double pressure, double gamma) {
  const double sound_if_positive = std::sqrt(gamma * pressure) / std::sqrt(density);
  return (density > 0.0) & (pressure > 0.0) ? sound_if_positive : 0.0;
}

/// The outer wave speeds S_L, S_R of the common case, and whether the problem is outside it.
struct Fan {
  double left_speed;
  double right_speed;
  bool defer;  ///< PVRS not trusted, or the fan inverted: hllc.cpp's business
};

/// The sound speeds and the PVRS star-pressure estimate (eq. 9.20) of a problem, and whether
/// hllc.cpp takes it: pressure ratio <= 2 and the estimate within [p_min, p_max].
struct Pvrs {
  double c_l, c_r, velocity_jump, pressure_min, pressure;
  bool trusted;
};

[[gnu::always_inline]] inline Pvrs pvrs_estimate(double rho_l, double u_l, double p_l,
                                                 double rho_r, double u_r, double p_r,
                                                 double gamma) {
  const double c_l = sound_speed(rho_l, p_l, gamma);
  const double c_r = sound_speed(rho_r, p_r, gamma);
  const double velocity_jump = u_r - u_l;
  const double pressure_min = std::min(p_l, p_r);
  const double pressure_max = std::max(p_l, p_r);
  const double pressure =
      std::max(0.0, 0.5 * (p_l + p_r) - 0.125 * velocity_jump * (rho_l + rho_r) * (c_l + c_r));
  const bool trusted = (pressure_max <= 2.0 * pressure_min) & (pressure_min <= pressure) &
                       (pressure <= pressure_max);
  return {c_l, c_r, velocity_jump, pressure_min, pressure, trusted};
}

[[gnu::always_inline]] inline Fan common_fan(double rho_l, double u_l, double p_l, double rho_r,
                                             double u_r, double p_r, double gamma) {
  const Pvrs e = pvrs_estimate(rho_l, u_l, p_l, rho_r, u_r, p_r, gamma);
  const double c_l = e.c_l, c_r = e.c_r, star_pressure = e.pressure;
  const bool pvrs = e.trusted;
  // Wave speeds (eqs. 10.59-10.61): with p* <= p_max only the lower-pressure side can be a
  // shock, so its shock factor is the only one computed (the other side's is never used).
  const bool left_lower = p_l < p_r;
  const double c_lower = left_lower ? c_l : c_r;
  const double p_lower = left_lower ? p_l : p_r;
  const double shock_offset =
      c_lower * std::sqrt(1.0 + (gamma + 1.0) / (2.0 * gamma) * (star_pressure / p_lower - 1.0));
  const double left_speed = u_l - (star_pressure <= p_l ? c_l : shock_offset);
  const double right_speed = u_r + (star_pressure <= p_r ? c_r : shock_offset);
  const bool defer = !pvrs | (left_speed >= right_speed);
  return {left_speed, right_speed, defer};
}

/// As common_fan, and also the problems whose star pressure hllc.cpp estimates by the two-shock
/// approximation (TSRS, Toro eq. 9.43: the PVRS value above p_min but not trusted), with both
/// sides' shock factors; only the two-rarefaction ones (TRRS, a pow) and inverted fans are
/// deferred. GSPH's pairs need it: where the pressures are nearly equal, the velocity jump puts
/// the PVRS value outside [p_min, p_max] (half the pairs of bench_sph's blast), while nearly all
/// of the FVM's faces pass common_fan's test.
[[gnu::always_inline]] inline Fan pvrs_or_two_shock_fan(double rho_l, double u_l, double p_l,
                                                        double rho_r, double u_r, double p_r,
                                                        double gamma) {
  const Pvrs e = pvrs_estimate(rho_l, u_l, p_l, rho_r, u_r, p_r, gamma);
  const double c_l = e.c_l, c_r = e.c_r, velocity_jump = e.velocity_jump;
  const double pressure_pvrs = e.pressure;
  const bool pvrs = e.trusted;
  const bool two_rarefaction = !pvrs & (pressure_pvrs < e.pressure_min);
  // TSRS g_K(p_PVRS), as hllc.cpp's two_shock_coefficient.
  const double g_l = std::sqrt(2.0 / ((gamma + 1.0) * rho_l) /
                               ((gamma - 1.0) / (gamma + 1.0) * p_l + pressure_pvrs));
  const double g_r = std::sqrt(2.0 / ((gamma + 1.0) * rho_r) /
                               ((gamma - 1.0) / (gamma + 1.0) * p_r + pressure_pvrs));
  const double pressure_tsrs = std::max(0.0, (g_l * p_l + g_r * p_r - velocity_jump) / (g_l + g_r));
  const double star = pvrs ? pressure_pvrs : pressure_tsrs;
  // Eq. 10.61 on each side (hllc.cpp's wave_speed_offset).
  const double factor = (gamma + 1.0) / (2.0 * gamma);
  const double shock_l = c_l * std::sqrt(1.0 + factor * (star / p_l - 1.0));
  const double shock_r = c_r * std::sqrt(1.0 + factor * (star / p_r - 1.0));
  const double left_speed = u_l - (star <= p_l ? c_l : shock_l);
  const double right_speed = u_r + (star <= p_r ? c_r : shock_r);
  const bool defer = two_rarefaction | (left_speed >= right_speed);
  return {left_speed, right_speed, defer};
}

/// The contact speed S* (eq. 10.37 as u_L + correction, so that S* = u exactly for equal
/// states), as hllc.cpp's wave_speeds.
[[gnu::always_inline]] inline double contact_speed(double rho_l, double u_l, double p_l,
                                                   double rho_r, double u_r, double p_r,
                                                   double left_speed, double right_speed) {
  const double left_mass = rho_l * (left_speed - u_l);
  const double right_mass = rho_r * (right_speed - u_r);
  const double mass_difference = left_mass - right_mass;
  const double correction = (p_r - p_l - right_mass * (u_r - u_l)) / mass_difference;
  return mass_difference < 0.0 ? u_l + correction : 0.5 * (u_l + u_r);
}

/// The star pressure of the fan (eq. 10.36), as hllc.cpp's hllc_star_state.
[[gnu::always_inline]] inline double star_pressure(double rho_l, double u_l, double p_l,
                                                   double left_speed, double contact) {
  return p_l + rho_l * (left_speed - u_l) * (contact - u_l);
}

}  // namespace blast::hllc_lanes
