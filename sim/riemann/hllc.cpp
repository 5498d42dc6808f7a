// HLLC approximate Riemann solver for the ideal-gas Euler equations with a passive tangential
// velocity.
//
// Reference: E. F. Toro, "Riemann Solvers and Numerical Methods for Fluid Dynamics", 3rd ed.,
// Springer 2009:
//   sec. 9.5.1    adaptive star-pressure estimate: PVRS (sec. 9.3), two-rarefaction (TRRS,
//                 sec. 9.4.1) or two-shock (TSRS, sec. 9.4.2), as used in sec. 10.5.2;
//   sec. 10.5.2   pressure-based wave speeds S_L = u_L - c_L q_L, S_R = u_R + c_R q_R (eqs.
//                 10.59-10.61);
//   sec. 10.4     contact speed S* (eq. 10.37), star pressure (eq. 10.36), HLLC flux with the
//                 star states U*K (eqs. 10.38-10.39).
// Also: P. Batten, N. Clarke, C. Lambert, D. M. Causon, SIAM J. Sci. Comput. 18 (1997) 1553.
#include "riemann/hllc.hpp"

#include "riemann/exact.hpp"

#include <algorithm>
#include <cmath>

namespace blast {
namespace {

/// One side of the face with its conserved variables and physical flux.
struct Side {
  double density;
  double normal_velocity;
  double tangential_velocity;
  double pressure;
  double sound_speed;
  double total_energy;  ///< rho E = p / (gamma - 1) + rho (u_n^2 + u_t^2) / 2
};

Side make_side(const RiemannState& state, double gamma) {
  // sqrt(gamma p) / sqrt(rho) rather than sqrt(gamma p / rho): no overflow for tiny densities.
  const double sound_speed = state.density > 0.0 && state.pressure > 0.0
                                 ? std::sqrt(gamma * state.pressure) / std::sqrt(state.density)
                                 : 0.0;
  const double speed_squared = state.normal_velocity * state.normal_velocity +
                               state.tangential_velocity * state.tangential_velocity;
  return {state.density,
          state.normal_velocity,
          state.tangential_velocity,
          state.pressure,
          sound_speed,
          state.pressure / (gamma - 1.0) + 0.5 * state.density * speed_squared};
}

/// The Euler flux F(U) normal to the face.
RiemannFlux physical_flux(const Side& side) {
  const double mass = side.density * side.normal_velocity;
  return {mass, mass * side.normal_velocity + side.pressure, mass * side.tangential_velocity,
          side.normal_velocity * (side.total_energy + side.pressure)};
}

/// Adaptive star-pressure estimate, sec. 9.5.1: PVRS unless the pressure ratio exceeds 2 or the
/// PVRS value leaves [p_min, p_max]; then TRRS below p_min, TSRS above.
double star_pressure_estimate(const Side& left, const Side& right, double gamma) {
  const double velocity_jump = right.normal_velocity - left.normal_velocity;
  const double pressure_min = std::min(left.pressure, right.pressure);
  const double pressure_max = std::max(left.pressure, right.pressure);
  const double pressure_pvrs =  // PVRS
      std::max(0.0, 0.5 * (left.pressure + right.pressure) -
                        0.125 * velocity_jump * (left.density + right.density) *
                            (left.sound_speed + right.sound_speed));
  if (pressure_max <= 2.0 * pressure_min && pressure_min <= pressure_pvrs &&
      pressure_pvrs <= pressure_max) {
    return pressure_pvrs;
  }
  if (pressure_pvrs < pressure_min) {  // TRRS; 0 if the rarefactions generate vacuum
    const double exponent = (gamma - 1.0) / (2.0 * gamma);
    const double numerator =
        std::max(0.0, left.sound_speed + right.sound_speed - 0.5 * (gamma - 1.0) * velocity_jump);
    const double denominator = left.sound_speed / std::pow(left.pressure, exponent) +
                               right.sound_speed / std::pow(right.pressure, exponent);
    return denominator > 0.0 ? std::pow(numerator / denominator, 1.0 / exponent) : 0.0;
  }
  const auto two_shock_coefficient = [&](const Side& side) {  // TSRS g_K(p_PVRS)
    return std::sqrt(2.0 / ((gamma + 1.0) * side.density) /
                     ((gamma - 1.0) / (gamma + 1.0) * side.pressure + pressure_pvrs));
  };
  const double g_left = two_shock_coefficient(left);
  const double g_right = two_shock_coefficient(right);
  return std::max(0.0, (g_left * left.pressure + g_right * right.pressure - velocity_jump) /
                           (g_left + g_right));
}

/// c_K q_K of eq. 10.61: q_K = 1 for a rarefaction (p* <= p_K), else the shock factor
/// sqrt(1 + (gamma + 1) / (2 gamma) (p* / p_K - 1)).
double wave_speed_offset(const Side& side, double star_pressure, double gamma) {
  if (star_pressure <= side.pressure) return side.sound_speed;
  return side.sound_speed *
         std::sqrt(1.0 + (gamma + 1.0) / (2.0 * gamma) * (star_pressure / side.pressure - 1.0));
}

/// Wave speeds S_L, S* and S_R of the HLLC fan.
struct WaveSpeeds {
  double left;
  double contact;
  double right;
};

WaveSpeeds wave_speeds(const Side& left, const Side& right, double gamma) {
  const double star_pressure = star_pressure_estimate(left, right, gamma);
  // Eq. 10.59. In strong collisions the two-shock estimate of p* can be 40% low and the fan
  // inverts (S_L > S_R, seen from symmetric Mach-3 collisions on): the flux would then be the
  // upwind F(U_L) of one side only, wrong and mirror-asymmetric. Only then (rare: ~0.5% of
  // random moderate states, and strong shock-shock or shock-wall collisions) the speeds are
  // recomputed from the exact solver's p*, which gives the true shock speeds; Davis' acoustic
  // bounds remain as a last resort. Where the fan is ordered (every Toro test) Toro's speeds
  // stand.
  double left_speed = left.normal_velocity - wave_speed_offset(left, star_pressure, gamma);
  double right_speed = right.normal_velocity + wave_speed_offset(right, star_pressure, gamma);
  if (left_speed >= right_speed) {
    const double exact_pressure =
        exact_star_state({left.density, left.normal_velocity, left.tangential_velocity,
                          left.pressure},
                         {right.density, right.normal_velocity, right.tangential_velocity,
                          right.pressure},
                         gamma)
            .pressure;
    left_speed = left.normal_velocity - wave_speed_offset(left, exact_pressure, gamma);
    right_speed = right.normal_velocity + wave_speed_offset(right, exact_pressure, gamma);
  }
  if (left_speed >= right_speed) {
    left_speed = std::min(left_speed, right.normal_velocity - right.sound_speed);
    right_speed = std::max(right_speed, left.normal_velocity + left.sound_speed);
  }
  // Eq. 10.37 written as u_L + correction, so that S* = u exactly for equal states. The mass
  // fluxes through the outer waves are left_mass < 0 < right_mass for non-vacuum states.
  const double left_mass = left.density * (left_speed - left.normal_velocity);
  const double right_mass = right.density * (right_speed - right.normal_velocity);
  const double mass_difference = left_mass - right_mass;
  const double contact_speed =
      mass_difference < 0.0
          ? left.normal_velocity + (right.pressure - left.pressure -
                                    right_mass * (right.normal_velocity - left.normal_velocity)) /
                                       mass_difference
          : 0.5 * (left.normal_velocity + right.normal_velocity);
  return {left_speed, contact_speed, right_speed};
}

/// F*K = F_K + S_K (U*K - U_K), eq. 10.38, with the star state U*K of eq. 10.39,
///   U*K = rho_K (S_K - u_K) / (S_K - S*) [1, S*, u_tK, E_K / rho_K + (S* - u_K) (S* + p_K /
///   (rho_K (S_K - u_K)))],
/// written as the jump U*K - U_K = (S* - u_K) / (S_K - S*) [rho_K, rho_K S_K, rho_K u_tK,
/// rho E_K + p_K + rho_K (S_K - u_K) S*], so that F*K = F_K exactly when S* = u_K.
RiemannFlux star_flux(const Side& side, double outer_speed, double contact_speed) {
  const double jump_factor = (contact_speed - side.normal_velocity) / (outer_speed - contact_speed);
  const RiemannFlux flux = physical_flux(side);
  const double density_jump = jump_factor * side.density;
  const double energy_jump =
      jump_factor * (side.total_energy + side.pressure +
                     side.density * (outer_speed - side.normal_velocity) * contact_speed);
  return {flux.mass + outer_speed * density_jump,
          flux.normal_momentum + outer_speed * density_jump * outer_speed,
          flux.tangential_momentum + outer_speed * density_jump * side.tangential_velocity,
          flux.energy + outer_speed * energy_jump};
}

}  // namespace

StarState hllc_star_state(const RiemannState& left_state, const RiemannState& right_state,
                          double gamma) {
  const Side left = make_side(left_state, gamma);
  const Side right = make_side(right_state, gamma);
  const WaveSpeeds speeds = wave_speeds(left, right, gamma);
  const double star_pressure =  // eq. 10.36
      left.pressure +
      left.density * (speeds.left - left.normal_velocity) * (speeds.contact - left.normal_velocity);
  return {star_pressure, speeds.contact};
}

RiemannFlux hllc_flux(const RiemannState& left_state, const RiemannState& right_state,
                      double gamma) {
  const Side left = make_side(left_state, gamma);
  const Side right = make_side(right_state, gamma);
  const WaveSpeeds speeds = wave_speeds(left, right, gamma);
  if (0.0 <= speeds.left) return physical_flux(left);
  if (0.0 <= speeds.contact) return star_flux(left, speeds.left, speeds.contact);
  if (0.0 < speeds.right) return star_flux(right, speeds.right, speeds.contact);
  return physical_flux(right);
}

}  // namespace blast
