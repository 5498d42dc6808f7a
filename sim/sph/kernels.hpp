// Smoothing kernels W(r, h) in two dimensions and their gradients, as small pure functions.
//
//   Gaussian (paper Eq. 22; Liu & Liu 2010): W = exp(-q^2) / (N pi h^2) for q = r/h < 3, else 0.
//     Eq. 22 prints the 1D factor 1/(h sqrt(pi)); in 2D it is 1/(pi h^2). We also divide by
//     N = 1 - exp(-9), the mass of the tail beyond 3h, so that the truncated kernel integrates to
//     exactly 1 (PySPH leaves it out: a 1.2e-4 relative difference in every sum).
//   Cubic spline (M4, Monaghan & Lattanzio 1985), support 2h, sigma = 10 / (7 pi h^2):
//     W = sigma (1 - 3/2 q^2 + 3/4 q^3) for q < 1, sigma (2 - q)^3 / 4 for 1 <= q < 2.
//
// Gradients: grad_i W(r_ij, h) = x_ij (1/r) dW/dr = x_ij F(r, h), with x_ij = x_i - x_j; the
// kernels return F so that callers never divide by r (F is finite at r = 0). For the Gaussian
// F = -2 W / h^2, so one exponential gives both.
// Arguments are r^2 and 1/h, so that the Gaussian needs no square root.
#pragma once

#include <cmath>
#include <numbers>

#include "sph/fast_exp.hpp"

namespace blast::sph {

/// W and F = (1/r) dW/dr at one separation.
struct KernelValue {
  double w = 0.0;
  double f = 0.0;
};

struct GaussianKernel {
  static constexpr double support = 3.0;  ///< W = 0 for r >= support * h
  /// 1 / (pi (1 - e^-9)): the truncated kernel integrates to 1.
  static constexpr double sigma = 1.0 / (std::numbers::pi * (1.0 - 1.2340980408667956e-4));

  [[nodiscard]] static KernelValue eval(double r2, double inv_h) {
    const double inv_h2 = inv_h * inv_h;
    const double q2 = r2 * inv_h2;
    const double w = q2 < support * support ? sigma * inv_h2 * exp_nonpositive(-q2) : 0.0;
    return {w, -2.0 * inv_h2 * w};
  }
  [[nodiscard]] static double weight(double r2, double inv_h) { return eval(r2, inv_h).w; }
};

struct CubicSplineKernel {
  static constexpr double support = 2.0;
  static constexpr double sigma = 10.0 / (7.0 * std::numbers::pi);

  [[nodiscard]] static KernelValue eval(double r2, double inv_h) {
    const double inv_h2 = inv_h * inv_h;
    const double q = std::sqrt(r2 * inv_h2);
    const double s = sigma * inv_h2;
    const double two_minus_q = 2.0 - q;
    if (q < 1.0) {
      return {s * (1.0 - 1.5 * q * q + 0.75 * q * q * q), s * inv_h2 * (-3.0 + 2.25 * q)};
    }
    if (q < 2.0) {
      return {s * 0.25 * two_minus_q * two_minus_q * two_minus_q,
              -0.75 * s * inv_h2 * two_minus_q * two_minus_q / q};
    }
    return {0.0, 0.0};
  }
  [[nodiscard]] static double weight(double r2, double inv_h) { return eval(r2, inv_h).w; }
};

}  // namespace blast::sph
