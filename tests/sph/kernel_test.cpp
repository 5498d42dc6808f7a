// The smoothing kernels: the vectorisable exponential against std::exp, normalisation in 2D,
// compact support, and the gradient against finite differences of W.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "sph/kernels.hpp"

using namespace blast::sph;

namespace {

/// Integral of W(r, h) over the plane in polar coordinates (composite Simpson in r).
template <class Kernel>
double kernel_integral(double h) {
  const int n = 20000;
  // Up to just inside the cut, where the Gaussian jumps to 0 (e^-9 of its peak).
  const double r_max = Kernel::support * h * (1.0 - 1e-13), step = r_max / n;
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double r = k * step;
    const double weight = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    sum += weight * 2.0 * std::numbers::pi * r * Kernel::weight(r * r, 1.0 / h);
  }
  return sum * step / 3.0;
}

template <class Kernel>
void check_gradient_against_differences(double h) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const double eps = 1e-6 * h;
  for (int trial = 0; trial < 200; ++trial) {
    const double x = uniform(rng) * Kernel::support * h * 0.7;
    const double y = uniform(rng) * Kernel::support * h * 0.7;
    auto w = [&](double a, double b) { return Kernel::weight(a * a + b * b, 1.0 / h); };
    const double fd_x = (w(x + eps, y) - w(x - eps, y)) / (2.0 * eps);
    const double fd_y = (w(x, y + eps) - w(x, y - eps)) / (2.0 * eps);
    const double f = Kernel::eval(x * x + y * y, 1.0 / h).f;
    const double scale = 1.0 / (h * h * h);
    CHECK(std::abs(x * f - fd_x) < 1e-6 * scale);
    CHECK(std::abs(y * f - fd_y) < 1e-6 * scale);
  }
}

}  // namespace

TEST_CASE("exp_nonpositive agrees with std::exp to about one ulp", "[sph][kernel]") {
  double worst = 0.0;
  for (int k = 0; k <= 200000; ++k) {
    const double x = -699.0 * k / 200000.0 - 1e-7 * (k % 13);
    const double exact = std::exp(x);
    worst = std::max(worst, std::abs(exp_nonpositive(x) - exact) / exact);
  }
  CHECK(worst < 4e-16);
  CHECK(exp_nonpositive(0.0) == 1.0);
  CHECK(exp_nonpositive(-800.0) > 0.0);  // clamped, never 0 or denormal
}

TEST_CASE("Gaussian and cubic spline integrate to one in 2D", "[sph][kernel]") {
  for (double h : {0.01, 1.0, 3.7}) {
    // The truncated Gaussian is renormalised: exactly 1 (not 1 - e^-9); the 1D factor printed in
    // the paper's Eq. 22, 1/(h sqrt(pi)), would give sqrt(pi) h instead.
    CHECK(kernel_integral<GaussianKernel>(h) == Approx(1.0).epsilon(1e-10));
    CHECK(kernel_integral<CubicSplineKernel>(h) == Approx(1.0).epsilon(1e-10));
  }
}

TEST_CASE("kernels vanish outside their support and peak at the centre", "[sph][kernel]") {
  const double h = 0.5;
  CHECK(GaussianKernel::weight(std::pow(3.0 * h, 2), 1.0 / h) == 0.0);
  CHECK(GaussianKernel::weight(std::pow(2.999 * h, 2), 1.0 / h) > 0.0);
  CHECK(CubicSplineKernel::weight(std::pow(2.0 * h, 2), 1.0 / h) == 0.0);
  CHECK(GaussianKernel::weight(0.0, 1.0 / h) ==
        Approx(1.0 / (std::numbers::pi * h * h * (1.0 - std::exp(-9.0)))));
  CHECK(CubicSplineKernel::weight(0.0, 1.0 / h) == Approx(10.0 / (7.0 * std::numbers::pi * h * h)));
  // Continuity of the spline at q = 1.
  CHECK(CubicSplineKernel::weight(std::pow(0.999999 * h, 2), 1.0 / h) ==
        Approx(CubicSplineKernel::weight(std::pow(1.000001 * h, 2), 1.0 / h)).epsilon(1e-5));
}

TEST_CASE("kernel gradients match finite differences of W", "[sph][kernel]") {
  check_gradient_against_differences<GaussianKernel>(0.3);
  check_gradient_against_differences<CubicSplineKernel>(0.3);
  // F = (1/r) dW/dr stays finite at r = 0.
  CHECK(std::isfinite(GaussianKernel::eval(0.0, 2.0).f));
  CHECK(std::isfinite(CubicSplineKernel::eval(0.0, 2.0).f));
}
