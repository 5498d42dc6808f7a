// Exact Riemann solver for the ideal-gas Euler equations (Toro, 3rd ed., chapter 4):
// Newton iteration on the pressure function f(p) = f_L(p) + f_R(p) + (u_R - u_L) = 0 (eq. 4.5),
// with an adaptive initial guess (sec. 4.3.2 / 9.5.1), vacuum handled explicitly (sec. 4.6),
// sampling of the self-similar solution at x/t (sec. 4.5), and the Godunov flux on the t axis.
#pragma once

#include "riemann/riemann_types.hpp"

namespace blast {

/// Star pressure and contact velocity. Where the data generate vacuum (Toro eq. 4.40), the
/// returned pressure is 0 and the velocity is the mean of the two vacuum-front speeds; callers
/// that need the full structure use exact_sample.
[[nodiscard]] StarState exact_star_state(const RiemannState& left, const RiemannState& right,
                                         double gamma);

/// The exact solution at the similarity coordinate s = x / t (sec. 4.5, 4.6 for vacuum).
[[nodiscard]] RiemannState exact_sample(const RiemannState& left, const RiemannState& right,
                                        double gamma, double s);

/// Godunov flux: the physical flux of the exact solution at s = 0.
[[nodiscard]] RiemannFlux exact_flux(const RiemannState& left, const RiemannState& right,
                                     double gamma);

}  // namespace blast
