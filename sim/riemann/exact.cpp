// Exact Riemann solver for the ideal-gas Euler equations with a passive tangential velocity.
//
// Reference: E. F. Toro, "Riemann Solvers and Numerical Methods for Fluid Dynamics", 3rd ed.,
// Springer 2009:
//   sec. 4.2-4.3  pressure function f(p) = f_L(p) + f_R(p) + (u_R - u_L) (eqs. 4.5-4.8), its
//                 derivative (eq. 4.37), u* (eq. 4.9), Newton-Raphson on p (sec. 4.3.2);
//   sec. 9.5.1    adaptive initial guess: PVRS (sec. 9.3), two-rarefaction (TRRS, sec. 9.4.1)
//                 or two-shock (TSRS, sec. 9.4.2) estimate;
//   sec. 4.5      sampling of the self-similar solution at s = x / t;
//   sec. 4.6      vacuum: pressure positivity condition (eq. 4.40), vacuum left/right state and
//                 vacuum generation;
//   sec. 4.8      the tangential velocity is a passive scalar carried by the contact.
// A state with zero density is a vacuum. The right wave is always sampled as the left wave of
// the mirrored problem (x -> -x, u -> -u), so the two sides cannot drift apart.
#include "riemann/exact.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace blast {
namespace {

constexpr double kRelativeTolerance = 1e-12;
constexpr int kMaxNewtonIterations = 100;

/// One side of the problem with its sound speed (zero in a vacuum).
struct Side {
  double density;
  double normal_velocity;
  double tangential_velocity;
  double pressure;
  double sound_speed;
  [[nodiscard]] bool is_vacuum() const { return density <= 0.0; }
};

Side make_side(const RiemannState& state, double gamma) {
  const double sound_speed =
      state.density > 0.0 ? std::sqrt(gamma * state.pressure / state.density) : 0.0;
  return {state.density, state.normal_velocity, state.tangential_velocity, state.pressure,
          sound_speed};
}

Side mirrored(Side side) {
  side.normal_velocity = -side.normal_velocity;
  return side;
}

RiemannState mirrored(RiemannState state) {
  state.normal_velocity = -state.normal_velocity;
  return state;
}

RiemannState initial_state(const Side& side) {
  return {side.density, side.normal_velocity, side.tangential_velocity, side.pressure};
}

/// Vacuum carries no mass, momentum or energy; its velocity is set to s so that the velocity is
/// continuous through the vacuum fronts.
RiemannState vacuum_state(double s) {
  return {0.0, s, 0.0, 0.0};
}

/// Speeds of the vacuum fronts ending a left / right rarefaction, S_*L = u_L + 2 c_L / (gamma - 1)
/// and S_*R = u_R - 2 c_R / (gamma - 1) (sec. 4.6).
double left_vacuum_front_speed(const Side& left, double gamma) {
  return left.normal_velocity + 2.0 * left.sound_speed / (gamma - 1.0);
}
double right_vacuum_front_speed(const Side& right, double gamma) {
  return right.normal_velocity - 2.0 * right.sound_speed / (gamma - 1.0);
}

struct PressureFunction {
  double value;
  double derivative;
};

/// f_K(p) (eqs. 4.6-4.7, constants A_K, B_K of eq. 4.8) and f_K'(p) (eq. 4.37): the shock branch
/// for p > p_K, the rarefaction branch otherwise.
PressureFunction side_pressure_function(double pressure, const Side& side, double gamma) {
  if (pressure > side.pressure) {
    const double coefficient_a = 2.0 / ((gamma + 1.0) * side.density);
    const double coefficient_b = (gamma - 1.0) / (gamma + 1.0) * side.pressure;
    const double root = std::sqrt(coefficient_a / (pressure + coefficient_b));
    const double jump = pressure - side.pressure;
    return {jump * root, root * (1.0 - 0.5 * jump / (pressure + coefficient_b))};
  }
  const double pressure_ratio = pressure / side.pressure;
  return {
      2.0 * side.sound_speed / (gamma - 1.0) *
          (std::pow(pressure_ratio, (gamma - 1.0) / (2.0 * gamma)) - 1.0),
      std::pow(pressure_ratio, -(gamma + 1.0) / (2.0 * gamma)) / (side.density * side.sound_speed)};
}

/// f(p) = f_L(p) + f_R(p) + (u_R - u_L), eq. 4.5; increasing and concave in p.
PressureFunction pressure_function(double pressure, const Side& left, const Side& right,
                                   double gamma) {
  const PressureFunction f_left = side_pressure_function(pressure, left, gamma);
  const PressureFunction f_right = side_pressure_function(pressure, right, gamma);
  return {f_left.value + f_right.value + (right.normal_velocity - left.normal_velocity),
          f_left.derivative + f_right.derivative};
}

/// Adaptive initial guess, sec. 9.5.1: PVRS where the data are smooth, else TRRS or TSRS.
double initial_pressure_guess(const Side& left, const Side& right, double gamma) {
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
  if (pressure_pvrs < pressure_min) {  // TRRS: exact for two rarefactions
    const double exponent = (gamma - 1.0) / (2.0 * gamma);
    const double numerator =
        left.sound_speed + right.sound_speed - 0.5 * (gamma - 1.0) * velocity_jump;
    const double denominator = left.sound_speed / std::pow(left.pressure, exponent) +
                               right.sound_speed / std::pow(right.pressure, exponent);
    return std::pow(numerator / denominator, 1.0 / exponent);
  }
  const auto two_shock_coefficient = [&](const Side& side) {  // TSRS g_K(p_PVRS)
    return std::sqrt(2.0 / ((gamma + 1.0) * side.density) /
                     ((gamma - 1.0) / (gamma + 1.0) * side.pressure + pressure_pvrs));
  };
  const double g_left = two_shock_coefficient(left);
  const double g_right = two_shock_coefficient(right);
  return (g_left * left.pressure + g_right * right.pressure - velocity_jump) / (g_left + g_right);
}

/// Newton-Raphson on f(p) = 0 (sec. 4.3.2), stopping on a relative change below the tolerance.
/// An iterate that would leave p > 0 is replaced by half the previous one. Returns nothing if
/// the iteration does not converge.
std::optional<double> newton_star_pressure(const Side& left, const Side& right, double gamma,
                                           double guess) {
  double pressure = guess;
  for (int iteration = 0; iteration < kMaxNewtonIterations; ++iteration) {
    const PressureFunction f = pressure_function(pressure, left, right, gamma);
    double next = pressure - f.value / f.derivative;
    if (!std::isfinite(next)) return std::nullopt;
    if (next <= 0.0) next = 0.5 * pressure;
    const double relative_change = 2.0 * std::abs(next - pressure) / (next + pressure);
    pressure = next;
    if (relative_change < kRelativeTolerance) return pressure;
  }
  return std::nullopt;
}

/// Bisection fallback on [0, p_high]: f(0) < 0 when eq. 4.40 holds, and p_high is doubled from
/// max(p_L, p_R, guess) until f(p_high) >= 0.
double bisection_star_pressure(const Side& left, const Side& right, double gamma, double guess) {
  const auto f = [&](double pressure) {
    return pressure_function(pressure, left, right, gamma).value;
  };
  double low = 0.0;
  double high = std::max({left.pressure, right.pressure, guess, 1e-300});
  while (f(high) < 0.0 && std::isfinite(high)) high *= 2.0;
  for (int step = 0; step < 2200 && high - low > kRelativeTolerance * high; ++step) {
    const double middle = 0.5 * (low + high);
    if (f(middle) < 0.0) {
      low = middle;
    } else {
      high = middle;
    }
  }
  return 0.5 * (low + high);
}

/// Star region of a problem without vacuum: p* from f(p) = 0 and u* from eq. 4.9.
StarState solve_star_region(const Side& left, const Side& right, double gamma) {
  double guess = initial_pressure_guess(left, right, gamma);
  if (!(guess > 0.0) || !std::isfinite(guess)) guess = 0.5 * (left.pressure + right.pressure);
  const std::optional<double> newton = newton_star_pressure(left, right, gamma, guess);
  const double pressure = newton ? *newton : bisection_star_pressure(left, right, gamma, guess);
  const double f_left = side_pressure_function(pressure, left, gamma).value;
  const double f_right = side_pressure_function(pressure, right, gamma).value;
  const double velocity =
      0.5 * (left.normal_velocity + right.normal_velocity) + 0.5 * (f_right - f_left);
  return {pressure, velocity};
}

/// Pressure positivity condition, eq. 4.40: two rarefactions generate vacuum unless
/// 2 (c_L + c_R) / (gamma - 1) > u_R - u_L.
bool generates_vacuum(const Side& left, const Side& right, double gamma) {
  return 2.0 * (left.sound_speed + right.sound_speed) / (gamma - 1.0) <=
         right.normal_velocity - left.normal_velocity;
}

/// Inside the left rarefaction fan (sec. 4.5.1).
RiemannState left_fan_state(const Side& left, double gamma, double s) {
  const double base =
      std::max(0.0, 2.0 / (gamma + 1.0) + (gamma - 1.0) / ((gamma + 1.0) * left.sound_speed) *
                                              (left.normal_velocity - s));
  return {left.density * std::pow(base, 2.0 / (gamma - 1.0)),
          2.0 / (gamma + 1.0) * (left.sound_speed + 0.5 * (gamma - 1.0) * left.normal_velocity + s),
          left.tangential_velocity, left.pressure * std::pow(base, 2.0 * gamma / (gamma - 1.0))};
}

/// The solution left of the contact (s <= u*), sec. 4.5.1: the left wave is a shock if p* > p_L,
/// else a rarefaction (head u_L - c_L, tail u* - c*_L, isentropic star density). p* = 0 describes
/// a rarefaction into vacuum whose tail is the front u*.
RiemannState sample_left_wave(const Side& left, StarState star, double gamma, double s) {
  const double pressure_ratio = star.pressure / left.pressure;
  if (star.pressure > left.pressure) {
    const double shock_speed =
        left.normal_velocity -
        left.sound_speed * std::sqrt((gamma + 1.0) / (2.0 * gamma) * pressure_ratio +
                                     (gamma - 1.0) / (2.0 * gamma));
    if (s <= shock_speed) return initial_state(left);
    const double g6 = (gamma - 1.0) / (gamma + 1.0);
    return {left.density * (pressure_ratio + g6) / (g6 * pressure_ratio + 1.0), star.velocity,
            left.tangential_velocity, star.pressure};
  }
  const double head_speed = left.normal_velocity - left.sound_speed;
  if (s <= head_speed) return initial_state(left);
  const double star_sound_speed =
      left.sound_speed * std::pow(pressure_ratio, (gamma - 1.0) / (2.0 * gamma));
  if (s >= star.velocity - star_sound_speed) {
    return {left.density * std::pow(pressure_ratio, 1.0 / gamma), star.velocity,
            left.tangential_velocity, star.pressure};
  }
  return left_fan_state(left, gamma, s);
}

/// The solution right of the contact (sec. 4.5.2): the left wave of the mirrored problem.
RiemannState sample_right_wave(const Side& right, StarState star, double gamma, double s) {
  return mirrored(sample_left_wave(mirrored(right), {star.pressure, -star.velocity}, gamma, -s));
}

}  // namespace

StarState exact_star_state(const RiemannState& left_state, const RiemannState& right_state,
                           double gamma) {
  const Side left = make_side(left_state, gamma);
  const Side right = make_side(right_state, gamma);
  if (left.is_vacuum() && right.is_vacuum()) return {0.0, 0.0};
  if (left.is_vacuum()) return {0.0, right_vacuum_front_speed(right, gamma)};
  if (right.is_vacuum()) return {0.0, left_vacuum_front_speed(left, gamma)};
  if (generates_vacuum(left, right, gamma)) {
    return {0.0,
            0.5 * (left_vacuum_front_speed(left, gamma) + right_vacuum_front_speed(right, gamma))};
  }
  return solve_star_region(left, right, gamma);
}

RiemannState exact_sample(const RiemannState& left_state, const RiemannState& right_state,
                          double gamma, double s) {
  const Side left = make_side(left_state, gamma);
  const Side right = make_side(right_state, gamma);
  if (left.is_vacuum() && right.is_vacuum()) return vacuum_state(s);
  if (left.is_vacuum() || right.is_vacuum() || generates_vacuum(left, right, gamma)) {
    // Sec. 4.6: each non-vacuum side ends in a rarefaction into vacuum at its front speed.
    // A vacuum state has no front of its own: both fronts are then the other side's.
    const double left_front = left.is_vacuum() ? right_vacuum_front_speed(right, gamma)
                                               : left_vacuum_front_speed(left, gamma);
    const double right_front =
        right.is_vacuum() ? left_front : right_vacuum_front_speed(right, gamma);
    if (!left.is_vacuum() && s <= left_front) {
      return sample_left_wave(left, {0.0, left_front}, gamma, s);
    }
    if (!right.is_vacuum() && s >= right_front) {
      return sample_right_wave(right, {0.0, right_front}, gamma, s);
    }
    return vacuum_state(s);
  }
  const StarState star = solve_star_region(left, right, gamma);
  return s <= star.velocity ? sample_left_wave(left, star, gamma, s)
                            : sample_right_wave(right, star, gamma, s);
}

RiemannFlux exact_flux(const RiemannState& left, const RiemannState& right, double gamma) {
  const RiemannState face = exact_sample(left, right, gamma, 0.0);
  const double mass = face.density * face.normal_velocity;
  const double total_energy =
      face.pressure / (gamma - 1.0) + 0.5 * face.density *
                                          (face.normal_velocity * face.normal_velocity +
                                           face.tangential_velocity * face.tangential_velocity);
  return {mass, mass * face.normal_velocity + face.pressure, mass * face.tangential_velocity,
          face.normal_velocity * (total_energy + face.pressure)};
}

}  // namespace blast
