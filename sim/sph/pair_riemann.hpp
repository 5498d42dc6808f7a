// The exact star states of the GSPH pairs' Riemann problems, solved many at a time: the same
// problem as riemann/exact.cpp (Toro, 3rd ed., ch. 4: the root of f(p) = f_L + f_R + du, eqs.
// 4.5-4.9), with the same answer to about 1e-12, but far cheaper:
//   1. The iteration runs on w = p^beta, beta = (gamma - 1) / (2 gamma), not on p. With
//      q_K = p_K^-beta, the rarefaction branch (eq. 4.7) is linear in w:
//      f_K = 2 c_K / (gamma - 1) (w q_K - 1); the shock branch (eq. 4.6) needs p = w^n,
//      n = 2 gamma / (gamma - 1), which for gamma = 7/5 (n = 7) and 5/3 (n = 5) is a few
//      multiplications. So a Newton step costs no power at all (it cost two, exp(beta log(p /
//      p_K)) per side, 60 % of the solver), and the powers left are the two q_K of a problem.
//      The two-rarefaction estimate (TRRS, sec. 9.4.1) is then free, w = (c_L + c_R - (gamma - 1)
//      du / 2) / (c_L q_L + c_R q_R), and it is the start: exact for two rarefactions, and for
//      weak waves of any kind within O(jump^3) (shock and isentrope agree to second order),
//      where PVRS, the start before, was O(jump^2): one Newton step fewer for most neighbours.
//      Where PVRS says a shock is strong (p_PVRS >= p_min and not smooth, sec. 9.5.1), the
//      two-shock estimate TSRS starts instead (one power to make it a w). Other gammas take
//      w^n = exp(n log w) (fast_log.hpp, fast_exp.hpp), one power per step.
//   2. One Newton iteration is a dependent chain of a few tens of cycles: solved one after
//      another, the problems of a particle's pairs leave the core idle. A batch holds the
//      problems of many pairs as a struct of arrays and iterates all of them together in
//      branch-free SIMD loops (both branches of f_K are computed and one is selected; a
//      converged problem keeps its w while the others go on), so the lanes and the independent
//      problems fill the pipelines. Every loop over lanes is contiguous and vectorises (AVX2):
//      the lanes of a subset (strong-shock guesses, problems still iterating) are copied into
//      packed arrays first, since a loop that stores through a list of lanes needs a scatter,
//      which AVX2 lacks.
//   3. The stopping rule uses the quadratic convergence: riemann/exact.cpp stops once a step
//      changes p by less than 1e-12 (relative), which costs one more evaluation of f than
//      needed; here a step that changes p by less than 1e-6 (n dw / w) is the last (the next
//      iterate's error is about its square), and u* (eq. 4.9) comes from the f_K and their
//      derivatives in hand, carried to that iterate linearly (newton_step). The answers stay
//      within 1e-12 of exact.cpp's (a test checks 2e-12).
// The rare problems outside this path - data that generate vacuum (eq. 4.40), a vacuum state, an
// iteration that does not converge or leaves the finite numbers - go to exact_star_state, which
// handles them explicitly (vacuum fronts, bisection). The FVM keeps calling exact_star_state
// directly, so its results stay bit for bit what they were.
// A problem's answer depends only on its own data, never on the other problems of the batch (each
// lane does the same operations whatever its neighbours do), and the one-problem function below
// runs the same lane code: the pair loop and gsph_pair() agree bit for bit.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "riemann/exact.hpp"
#include "sph/fast_exp.hpp"
#include "sph/fast_log.hpp"

namespace blast::sph {

/// Constants of the gamma law used by the pressure function, computed once per step.
struct GammaConstants {
  double gamma = 1.4;
  double shock_a = 0.0;      ///< 2 / (gamma + 1): A_K = shock_a / rho_K (eq. 4.8)
  double shock_b = 0.0;      ///< (gamma - 1) / (gamma + 1): B_K = shock_b p_K
  double rarefaction = 0.0;  ///< 2 / (gamma - 1)
  double beta = 0.0;         ///< (gamma - 1) / (2 gamma): w = p^beta
  double inv_beta = 0.0;     ///< n = 2 gamma / (gamma - 1): p = w^n
  /// n when it is 5 or 7 (gamma = 5/3, 7/5), for which w^n is a few multiplications; else 0.
  int integer_exponent = 0;

  explicit GammaConstants(double g = 1.4)
      : gamma(g),
        shock_a(2.0 / (g + 1.0)),
        shock_b((g - 1.0) / (g + 1.0)),
        rarefaction(2.0 / (g - 1.0)),
        beta((g - 1.0) / (2.0 * g)),
        inv_beta(2.0 * g / (g - 1.0)) {
    for (int n : {5, 7}) {
      if (std::abs(inv_beta - n) <= 1e-12 * n) integer_exponent = n;
    }
  }
};

namespace pair_riemann_detail {

/// A Newton step that changes p by less than this (relative) leaves an error about its square:
/// see newton_step.
inline constexpr double kConvergedStep = 1e-6;
inline constexpr int kMaxNewtonIterations = 100;
/// Lane status: still iterating, converged, or handed to exact_star_state.
inline constexpr double kIterating = 0.0, kConverged = 1.0, kFullSolver = 2.0;
// The lane functions below are forced inline: a call inside a SIMD loop stops its vectorisation.

/// x^y for x > 0 (clamped to a normal number), by the inline log and exp.
[[gnu::always_inline]] [[nodiscard]] inline double power(double x, double y) {
  return exp_clamped(y * log_positive_normal(std::max(x, 1e-300)));
}

/// p = w^n and dp/dw = n w^(n - 1): N = 5 or 7 by multiplications, N = 0 any n by a power.
template <int N>
struct PressureOfW {
  double pressure, slope;
};
template <int N>
[[gnu::always_inline]] [[nodiscard]] inline PressureOfW<N> pressure_of(double w, double n) {
  if constexpr (N == 7) {
    const double w2 = w * w, w4 = w2 * w2, w6 = w4 * w2;
    return {w6 * w, 7.0 * w6};
  } else if constexpr (N == 5) {
    const double w2 = w * w, w4 = w2 * w2;
    return {w4 * w, 5.0 * w4};
  } else {
    const double p = power(w, n);
    return {p, n * p / w};
  }
}

/// The constants of one side that the pressure function uses (eqs. 4.6-4.8).
struct SideConstants {
  double sound_speed, shock_a, shock_b, rarefaction_scale;
  double inv_power;  ///< q_K = p_K^-beta: (p / p_K)^beta = w q_K
};

[[gnu::always_inline]] [[nodiscard]] inline SideConstants side_constants(double density,
                                                                         double pressure,
                                                                         const GammaConstants& g) {
  const double c = std::sqrt(g.gamma * pressure / density);
  return {c, g.shock_a / density, g.shock_b * pressure, g.rarefaction * c,
          power(pressure, -g.beta)};
}

/// f_K and df_K/dw at w (p = w^n, dp/dw = `slope`): the shock branch (eq. 4.6) for p > p_K, else
/// the rarefaction branch (eq. 4.7); both are computed and one is selected, so that the SIMD
/// loops have no branch.
[[gnu::always_inline]] inline void side_function(double w, double p, double slope, double p_k,
                                                 const SideConstants& k, double& value,
                                                 double& derivative) {
  const double inv_sum = 1.0 / (p + k.shock_b);
  const double root = std::sqrt(k.shock_a * inv_sum);
  const double jump = p - p_k;
  // Both branches evaluated unconditionally, then selected: GCC does not speculate a division
  // out of a conditional arm (it might trap), which would leave a branch and no vectorisation.
  const double shock_value = jump * root;
  const double shock_derivative = root * (1.0 - 0.5 * jump * inv_sum) * slope;
  const double rarefaction_value = k.rarefaction_scale * (w * k.inv_power - 1.0);
  const double rarefaction_derivative = k.rarefaction_scale * k.inv_power;
  const bool shock = p > p_k;
  value = shock ? shock_value : rarefaction_value;
  derivative = shock ? shock_derivative : rarefaction_derivative;
}

/// PVRS (eq. 9.20) and whether the data are smooth by sec. 9.5.1's test (p_max <= 2 p_min and
/// p_PVRS within [p_min, p_max]); PVRS decides which estimate starts the iteration.
[[gnu::always_inline]] [[nodiscard]] inline double pvrs_estimate(double rho_l, double u_l,
                                                                 double p_l, double rho_r,
                                                                 double u_r, double p_r,
                                                                 const SideConstants& l,
                                                                 const SideConstants& r,
                                                                 bool& smooth) {
  const double du = u_r - u_l;
  const double p_min = std::min(p_l, p_r), p_max = std::max(p_l, p_r);
  const double pvrs = std::max(
      0.0, 0.5 * (p_l + p_r) - 0.125 * du * (rho_l + rho_r) * (l.sound_speed + r.sound_speed));
  smooth = (p_max <= 2.0 * p_min) & (p_min <= pvrs) & (pvrs <= p_max);
  return pvrs;
}

/// The two-rarefaction estimate as a w (positive where newton_applies).
[[gnu::always_inline]] [[nodiscard]] inline double trrs_w(double u_l, double u_r,
                                                          const SideConstants& l,
                                                          const SideConstants& r,
                                                          const GammaConstants& g) {
  const double numerator = l.sound_speed + r.sound_speed - 0.5 * (g.gamma - 1.0) * (u_r - u_l);
  return numerator / (l.sound_speed * l.inv_power + r.sound_speed * r.inv_power);
}

/// Whether the two-shock estimate starts a problem instead (PVRS sees a shock, and not a weak one).
[[gnu::always_inline]] [[nodiscard]] inline bool strong_shock(double p_l, double p_r, double pvrs,
                                                              bool smooth) {
  return !smooth & (pvrs >= std::min(p_l, p_r));
}

/// The two-shock estimate (sec. 9.4.2, at p_PVRS) as a w; TRRS's w where it is not a positive
/// number.
[[gnu::always_inline]] [[nodiscard]] inline double tsrs_w(double u_l, double p_l, double u_r,
                                                          double p_r, double pvrs,
                                                          const SideConstants& l,
                                                          const SideConstants& r,
                                                          const GammaConstants& g,
                                                          double fallback) {
  const double g_l = std::sqrt(l.shock_a / (l.shock_b + pvrs));
  const double g_r = std::sqrt(r.shock_a / (r.shock_b + pvrs));
  const double tsrs = (g_l * p_l + g_r * p_r - (u_r - u_l)) / (g_l + g_r);
  const bool usable = (tsrs > 0.0) & (tsrs <= std::numeric_limits<double>::max());
  return usable ? power(tsrs, g.beta) : fallback;
}

/// One Newton step on f(w) from w: returns the next iterate and the new status.
/// Converged when the step changes p by less than kConvergedStep (relative: n dw / w): the
/// iteration converges quadratically, so the error of the next iterate is about the square of
/// the step, below 1e-12, and it is the answer; its u* (eq. 4.9) is the u* of the point
/// evaluated, from the values f_K in hand, carried to the next iterate by the derivatives in
/// hand, with an error of the same order. The evaluation that a stop on a step below 1e-12
/// (riemann/exact.cpp) and a separate u* pass would add is saved.
struct NewtonStep {
  double w;         ///< the next iterate (the answer once converged)
  double velocity;  ///< u* at the next iterate (meaningful once converged)
  double status;    ///< kIterating, kConverged or kFullSolver
};
// Returned by value, not through reference arguments: `omp simd` gives a local whose address
// is taken a per-lane array in memory, which GCC 12 then fails to vectorise.
template <int N>
[[gnu::always_inline]] [[nodiscard]] inline NewtonStep newton_step(double w, double u_l,
                                                                   double u_r, double p_l,
                                                                   double p_r,
                                                                   const SideConstants& l,
                                                                   const SideConstants& r,
                                                                   double n) {
  const PressureOfW<N> at = pressure_of<N>(w, n);
  double value_l, derivative_l, value_r, derivative_r;
  side_function(w, at.pressure, at.slope, p_l, l, value_l, derivative_l);
  side_function(w, at.pressure, at.slope, p_r, r, value_r, derivative_r);
  double next = w - (value_l + value_r + (u_r - u_l)) / (derivative_l + derivative_r);
  const bool finite = std::abs(next) <= std::numeric_limits<double>::max();  // false for NaN
  next = next <= 0.0 ? 0.5 * w : next;
  // n |dw| / w < tolerance, with w the mean of the two iterates, written without a division.
  const bool converged =
      finite & (2.0 * n * std::abs(next - w) < kConvergedStep * (next + w));
  const double u_evaluated = 0.5 * (u_l + u_r) + 0.5 * (value_r - value_l);
  const double u_next = u_evaluated + 0.5 * (derivative_r - derivative_l) * (next - w);
  return {finite ? next : w, u_next, !finite ? kFullSolver : converged ? kConverged : kIterating};
}

/// No vacuum state and no vacuum generated (eq. 4.40): the Newton path applies.
[[gnu::always_inline]] [[nodiscard]] inline bool newton_applies(double rho_l, double u_l, double rho_r, double u_r,
                                         const SideConstants& l, const SideConstants& r,
                                         const GammaConstants& g) {
  // & rather than &&: no branch in the SIMD loop.
  return (rho_l > 0.0) & (rho_r > 0.0) &
         (g.rarefaction * (l.sound_speed + r.sound_speed) > u_r - u_l);
}

/// (p*, u*) of one Riemann problem, by the batch's lane code.
template <int N>
[[nodiscard]] inline StarState one_star_state(const RiemannState& left, const RiemannState& right,
                                              const GammaConstants& g) {
  const double rho_l = left.density, u_l = left.normal_velocity, p_l = left.pressure;
  const double rho_r = right.density, u_r = right.normal_velocity, p_r = right.pressure;
  if (!(rho_l > 0.0) || !(rho_r > 0.0)) return exact_star_state(left, right, g.gamma);
  const SideConstants l = side_constants(rho_l, p_l, g), r = side_constants(rho_r, p_r, g);
  if (!newton_applies(rho_l, u_l, rho_r, u_r, l, r, g)) {
    return exact_star_state(left, right, g.gamma);
  }
  bool smooth = false;
  const double pvrs = pvrs_estimate(rho_l, u_l, p_l, rho_r, u_r, p_r, l, r, smooth);
  double w = trrs_w(u_l, u_r, l, r, g);
  if (strong_shock(p_l, p_r, pvrs, smooth)) w = tsrs_w(u_l, p_l, u_r, p_r, pvrs, l, r, g, w);
  for (int iteration = 0; iteration < kMaxNewtonIterations; ++iteration) {
    const NewtonStep step = newton_step<N>(w, u_l, u_r, p_l, p_r, l, r, g.inv_beta);
    if (step.status == kConverged) {
      return {pressure_of<N>(step.w, g.inv_beta).pressure, step.velocity};
    }
    if (step.status == kFullSolver) break;
    w = step.w;
  }
  return exact_star_state(left, right, g.gamma);
}

}  // namespace pair_riemann_detail

/// (p*, u*) of one Riemann problem, by the batch's lane code (for gsph_pair and the tests).
[[nodiscard]] inline StarState pair_exact_star_state(const RiemannState& left,
                                                     const RiemannState& right,
                                                     const GammaConstants& g) {
  using namespace pair_riemann_detail;
  if (g.integer_exponent == 7) return one_star_state<7>(left, right, g);
  if (g.integer_exponent == 5) return one_star_state<5>(left, right, g);
  return one_star_state<0>(left, right, g);
}

/// Many Riemann problems, solved together: add() them (or resize() and write them through
/// problems()), solve(), read star().
class PairRiemannBatch {
 public:
  void clear() { size_ = 0; }
  [[nodiscard]] std::size_t size() const { return size_; }

  /// Problems 0 .. n - 1, to be written through problems() before solve().
  void resize(std::size_t n) {
    while (rho_l_.size() < n) grow();
    size_ = n;
  }
  struct Problems {
    double *rho_l, *u_l, *p_l, *rho_r, *u_r, *p_r;
  };
  [[nodiscard]] Problems problems() {
    return {rho_l_.data(), u_l_.data(), p_l_.data(), rho_r_.data(), u_r_.data(), p_r_.data()};
  }

  /// Adds the problem (left, right) of positive densities and pressures; returns its slot.
  std::size_t add(const RiemannState& left, const RiemannState& right) {
    if (size_ == rho_l_.size()) grow();
    const std::size_t k = size_++;
    rho_l_[k] = left.density, u_l_[k] = left.normal_velocity, p_l_[k] = left.pressure;
    rho_r_[k] = right.density, u_r_[k] = right.normal_velocity, p_r_[k] = right.pressure;
    return k;
  }

  void solve(const GammaConstants& g) {
    if (g.integer_exponent == 7) {
      solve_with<7>(g);
    } else if (g.integer_exponent == 5) {
      solve_with<5>(g);
    } else {
      solve_with<0>(g);
    }
  }

  [[nodiscard]] StarState star(std::size_t k) const { return {p_[k], u_[k]}; }

 private:
  template <int N>
  void solve_with(const GammaConstants& g);
  void grow();

  std::size_t size_ = 0;
  std::vector<double> rho_l_, u_l_, p_l_, rho_r_, u_r_, p_r_;        // the problems
  /// Side constants, one array per member (SoA, so the SIMD loops load them contiguously).
  struct SideArrays {
    std::vector<double> sound_speed, shock_a, shock_b, rarefaction_scale, inv_power;
    void resize(std::size_t n) {
      for (auto* a : {&sound_speed, &shock_a, &shock_b, &rarefaction_scale, &inv_power}) {
        a->resize(n);
      }
    }
  };
  struct SidePointers {
    double *sound_speed, *shock_a, *shock_b, *rarefaction_scale, *inv_power;
    explicit SidePointers(SideArrays& a)
        : sound_speed(a.sound_speed.data()),
          shock_a(a.shock_a.data()),
          shock_b(a.shock_b.data()),
          rarefaction_scale(a.rarefaction_scale.data()),
          inv_power(a.inv_power.data()) {}
    [[gnu::always_inline]] void store(long k, const pair_riemann_detail::SideConstants& c) const {
      sound_speed[k] = c.sound_speed, shock_a[k] = c.shock_a, shock_b[k] = c.shock_b;
      rarefaction_scale[k] = c.rarefaction_scale, inv_power[k] = c.inv_power;
    }
    [[gnu::always_inline]] pair_riemann_detail::SideConstants load(long k) const {
      return {sound_speed[k], shock_a[k], shock_b[k], rarefaction_scale[k], inv_power[k]};
    }
  };
  SideArrays left_, right_;              // the problems' side constants
  std::vector<double> w_, p_, u_, status_;  // the iterates and the answers
  /// A subset of the problems (the strong-shock guesses, the lanes still iterating) copied into
  /// contiguous arrays: AVX2 has no scatter, so a loop that stores through a list of lanes
  /// stays scalar, while one over packed lanes vectorises.
  struct Packed {
    std::vector<std::uint32_t> lane;  ///< the problem each packed slot holds
    std::vector<double> w, u_l, u_r, p_l, p_r, u, status;
    SideArrays left, right;
    void resize(std::size_t n) {
      lane.resize(n);
      for (auto* a : {&w, &u_l, &u_r, &p_l, &p_r, &u, &status}) a->resize(n);
      left.resize(n);
      right.resize(n);
    }
  };
  Packed packed_;
  /// Copies problem k (with its current w) into packed slot a.
  void pack(long a, long k);
  /// Moves packed slot from to slot to (to <= from).
  void repack(long to, long from);
};

inline void PairRiemannBatch::grow() {
  const std::size_t n = std::max<std::size_t>(256, 2 * rho_l_.size());
  for (std::vector<double>* a :
       {&rho_l_, &u_l_, &p_l_, &rho_r_, &u_r_, &p_r_, &w_, &p_, &u_, &status_}) {
    a->resize(n);
  }
  left_.resize(n);
  right_.resize(n);
  packed_.resize(n);
}

inline void PairRiemannBatch::pack(long a, long k) {
  Packed& q = packed_;
  const SidePointers left(left_), right(right_), packed_left(q.left), packed_right(q.right);
  q.lane[a] = static_cast<std::uint32_t>(k);
  q.w[a] = w_[k], q.u_l[a] = u_l_[k], q.u_r[a] = u_r_[k], q.p_l[a] = p_l_[k], q.p_r[a] = p_r_[k];
  packed_left.store(a, left.load(k));
  packed_right.store(a, right.load(k));
}

inline void PairRiemannBatch::repack(long to, long from) {
  Packed& q = packed_;
  const SidePointers left(q.left), right(q.right);
  q.lane[to] = q.lane[from];
  q.w[to] = q.w[from], q.u_l[to] = q.u_l[from], q.u_r[to] = q.u_r[from];
  q.p_l[to] = q.p_l[from], q.p_r[to] = q.p_r[from];
  left.store(to, left.load(from));
  right.store(to, right.load(from));
}

// Compiled once, in pair_riemann.cpp, with the project's optimisation flags: a copy of this
// function instantiated in another translation unit (a test's, a benchmark's) may be compiled
// without them, scalar, and the linker keeps one copy for the whole program.
extern template void PairRiemannBatch::solve_with<7>(const GammaConstants&);
extern template void PairRiemannBatch::solve_with<5>(const GammaConstants&);
extern template void PairRiemannBatch::solve_with<0>(const GammaConstants&);

}  // namespace blast::sph
