// log(x) for positive normal x, written like fast_exp.hpp so that it inlines (and vectorises):
// the exact Riemann solver of the pair loop needs (p / p_K)^((gamma - 1) / (2 gamma)) in every
// Newton iteration on a rarefaction side, and libm's pow call was a sixth of the GSPH step.
// Method (as in Tang 1990 and the classic fdlibm log): x = 2^k m with m in [sqrt(1/2), sqrt(2)),
// log m = 2 atanh(s) = 2 (s + s^3/3 + s^5/5 + ...) with s = (m - 1) / (m + 1), |s| <= 0.1716, the
// series to s^25 (truncation < 1e-19 relative); k ln2 with ln2 split in two parts so that k ln2
// is exact. m - 1 is exact (Sterbenz), so the error is about 1-2 ulp (a test checks it against
// std::log). Zero, negative, denormal, infinite and NaN arguments are the caller's to avoid.
#pragma once

#include <bit>
#include <cstdint>

namespace blast::sph {

[[nodiscard]] inline double log_positive_normal(double x) {
  constexpr double kLn2High = 6.93147180369123816490e-01;  // 32 significant bits: k ln2 exact
  constexpr double kLn2Low = 1.90821492927058770002e-10;
  constexpr double kSqrt2 = 1.41421356237309504880;
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  // m in [1, 2) from the mantissa bits, then halved above sqrt(2) so that |s| stays small.
  double m = std::bit_cast<double>((bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL);
  // The biased exponent (0 to 2047) as a double without an integer conversion, which AVX2 has
  // not got for 64-bit lanes (it kept the pair solver's loops scalar): its bits placed in the
  // mantissa of 2^52, then 2^52 subtracted.
  constexpr double kTwo52 = 4503599627370496.0;
  const double biased = std::bit_cast<double>((bits >> 52) | std::bit_cast<std::uint64_t>(kTwo52));
  double k = (biased - kTwo52) - 1023.0;
  const bool high = m > kSqrt2;
  m = high ? 0.5 * m : m;
  k = high ? k + 1.0 : k;
  const double s = (m - 1.0) / (m + 1.0);
  const double s2 = s * s;
  // q = sum_{i=0}^{11} s^(2i) / (2i + 3) by Estrin's scheme in t = s^2 (pairs, then pairs in
  // t^2, t^4): five dependent steps instead of Horner's twelve, for the latency-bound Newton
  // loop of the pair solver; q's rounding is scaled by s^3 < 0.005 below, so it costs no ulp.
  const double t = s2, t2 = t * t, t4 = t2 * t2;
  const double q0 = 1.0 / 3.0 + t * (1.0 / 5.0), q1 = 1.0 / 7.0 + t * (1.0 / 9.0);
  const double q2 = 1.0 / 11.0 + t * (1.0 / 13.0), q3 = 1.0 / 15.0 + t * (1.0 / 17.0);
  const double q4 = 1.0 / 19.0 + t * (1.0 / 21.0), q5 = 1.0 / 23.0 + t * (1.0 / 25.0);
  const double q = (q0 + t2 * q1) + t4 * (q2 + t2 * q3) + (t4 * t4) * (q4 + t2 * q5);
  // 2 s + 2 s^3 q: the leading term carries only the rounding of s.
  const double log_m = 2.0 * s + 2.0 * s * s2 * q;
  return k * kLn2High + (k * kLn2Low + log_m);
}

}  // namespace blast::sph
