// exp(x) for x <= 0 (and, clamped, for any x), written so that loops calling it vectorise (no
// calls, no branches): the Gaussian kernel needs one exponential per particle pair and per stage,
// and a scalar libm call would dominate the neighbour loops (the pair Riemann solver needs it
// too, see pair_riemann.hpp). Method (Cody & Waite 1980; Tang 1989): x = k ln2 + r with
// k = round(x / ln2) and |r| <= ln2 / 2, ln2 split in two parts so that k ln2 is exact;
// exp(r) by its Taylor polynomial to degree 13 (truncation < 5e-18); 2^k built in the exponent
// bits. Relative error about 1 ulp (a test checks it against std::exp).
#pragma once

#include <bit>
#include <cstdint>

namespace blast::sph {

namespace fast_exp_detail {

/// exp(x) for x in [-700, 700] (the range reduction and polynomial below).
[[nodiscard]] inline double exp_in_range(double x) {
  constexpr double kLog2e = 1.4426950408889634074;
  constexpr double kLn2High = 6.93147180369123816490e-01;  // 32 significant bits: k ln2 exact
  constexpr double kLn2Low = 1.90821492927058770002e-10;
  constexpr double kShifter = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
  const double shifted = x * kLog2e + kShifter;
  const double k = shifted - kShifter;
  const double r = (x - k * kLn2High) - k * kLn2Low;
  // exp(r) = 1 + r (1 + r (1/2 + r Q(r))), Q = sum_{i=0}^{10} r^i / (i + 3)! by Estrin's scheme
  // (pairs, then pairs in r^2, r^4, r^8): a chain of seven dependent multiply-adds instead of
  // Horner's thirteen, and the loops that call this are bound by that chain's latency (bench_sph,
  // 100k, one thread: the pilot-density scan 0.195 -> 0.14 s a step). The three leading steps
  // stay in Horner form, where the rounding of the sum is decided: about 1 ulp, as Horner.
  const double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
  const double q0 = 1.0 / 6.0 + r * (1.0 / 24.0), q1 = 1.0 / 120.0 + r * (1.0 / 720.0);
  const double q2 = 1.0 / 5040.0 + r * (1.0 / 40320.0);
  const double q3 = 1.0 / 362880.0 + r * (1.0 / 3628800.0);
  const double q4 = 1.0 / 39916800.0 + r * (1.0 / 479001600.0);
  const double q5 = 1.0 / 6227020800.0;
  const double tail = (q0 + r2 * q1) + r4 * (q2 + r2 * q3) + r8 * (q4 + r2 * q5);
  const double p = 1.0 + r * (1.0 + r * (0.5 + r * tail));
  // The low mantissa bits of `shifted` hold k as an integer (the unit in the last place is 1).
  const std::int64_t k_int =
      std::bit_cast<std::int64_t>(shifted) - std::bit_cast<std::int64_t>(kShifter);
  const double two_to_k = std::bit_cast<double>((k_int + 1023) << 52);
  return p * two_to_k;
}

}  // namespace fast_exp_detail

[[nodiscard]] inline double exp_nonpositive(double x) {
  x = x < -700.0 ? -700.0 : x;  // keep 2^k a normal number
  return fast_exp_detail::exp_in_range(x);
}

/// exp(x) for any x, clamped to [-700, 700] (results between e^-700 and e^700).
[[nodiscard]] inline double exp_clamped(double x) {
  x = x < -700.0 ? -700.0 : x > 700.0 ? 700.0 : x;
  return fast_exp_detail::exp_in_range(x);
}

}  // namespace blast::sph
