// The exact star states of the GSPH pairs' Riemann problems, solved many at a time: the same
// method as riemann/exact.cpp (Toro, 3rd ed., ch. 4: Newton-Raphson on f(p) = f_L + f_R + du,
// eqs. 4.5-4.9 and 4.37, from the adaptive guess of sec. 9.5.1), with the same answer to about
// 1e-12, but far cheaper:
//   1. One Newton iteration is a dependent chain (a power, three divisions) of a few hundred
//      cycles: solved one after another, the problems of a particle's pairs leave the core idle.
//      A batch holds the problems of many pairs as a struct of arrays and iterates all of them
//      together in branch-free SIMD loops (both branches of f_K are computed and one is
//      selected; a converged problem keeps its pressure while the others go on), so the
//      lanes and the independent problems fill the pipelines.
//   2. A rarefaction side costs one power per iteration, not two: with beta = (gamma - 1) / (2
//      gamma) and z = (p / p_K)^beta, f_K = 2 c_K / (gamma - 1) (z - 1) and, since -(gamma + 1) /
//      (2 gamma) = beta - 1, f_K' = z (p_K / p) / (rho_K c_K). The power is exp(beta log(p / p_K))
//      with the inline log and exp of fast_log.hpp and fast_exp.hpp, which vectorise.
//   3. The side constants (c_K, A_K, B_K, 2 c_K / (gamma - 1), 1 / (rho_K c_K)) are computed once
//      per problem, the gamma constants once per step.
//   4. Most GSPH pairs are neighbours in smooth flow (94 % of sod-sph's), where PVRS is the guess
//      and one Newton step meets the tolerance. So the guess's TRRS and TSRS (three powers, two
//      roots) are computed only for the lanes that are not smooth, packed together. Measured
//      with callgrind on sod-sph (22 steps): the solver 1.59e9 -> 1.18e9 instructions.
//   5. The stopping rule uses the quadratic convergence: riemann/exact.cpp stops once a step
//      changes p by less than 1e-12 (relative), which costs one more evaluation of f than
//      needed; here a step below 1e-6 is the last (the next iterate's error is about its
//      square), and u* (eq. 4.9) comes from the f_K and f_K' in hand, carried to that iterate
//      linearly (newton_step). The answers stay within 1e-12 of exact.cpp's (a test checks 2e-12;
//      measured 7.6e-13), and a step of bench_sph costs 10 % less.
//   6. Every loop over lanes is contiguous and vectorises (AVX2): the lanes of a subset (rough
//      guesses, problems still iterating) are copied into packed arrays first, since a loop
//      that stores through a list of lanes needs a scatter, which AVX2 lacks; the log's
//      exponent becomes a double without a 64-bit integer conversion (fast_log.hpp), and
//      newton_step returns its results rather than writing through references. bench_sph
//      (exact, 100k, one thread): 75k -> 105k particle-updates/s.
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
  double beta = 0.0;         ///< (gamma - 1) / (2 gamma)
  double inv_beta = 0.0;     ///< 2 gamma / (gamma - 1)

  explicit GammaConstants(double g = 1.4)
      : gamma(g),
        shock_a(2.0 / (g + 1.0)),
        shock_b((g - 1.0) / (g + 1.0)),
        rarefaction(2.0 / (g - 1.0)),
        beta((g - 1.0) / (2.0 * g)),
        inv_beta(2.0 * g / (g - 1.0)) {}
};

namespace pair_riemann_detail {

inline constexpr double kRelativeTolerance = 1e-12;  // as riemann/exact.cpp
/// A Newton step below this (relative) leaves an error about its square: see newton_step.
inline constexpr double kConvergedStep = 1e-6;
inline constexpr int kMaxNewtonIterations = 100;
/// Lane status: still iterating, converged, or handed to exact_star_state.
inline constexpr double kIterating = 0.0, kConverged = 1.0, kFullSolver = 2.0;
// The lane functions below are forced inline: a call inside a SIMD loop stops its vectorisation.

/// x^beta for x > 0 (normal), by the inline log and exp.
[[gnu::always_inline]] [[nodiscard]] inline double power(double x, double beta) {
  return exp_clamped(beta * log_positive_normal(x));
}

/// The constants of one side that the pressure function uses (eqs. 4.6-4.8).
struct SideConstants {
  double sound_speed, shock_a, shock_b, rarefaction_scale, rarefaction_slope, inv_pressure;
};

[[gnu::always_inline]] [[nodiscard]] inline SideConstants side_constants(double density, double pressure,
                                                  const GammaConstants& g) {
  const double c = std::sqrt(g.gamma * pressure / density);
  return {c, g.shock_a / density, g.shock_b * pressure, g.rarefaction * c, 1.0 / (density * c),
          1.0 / pressure};
}

/// f_K(p) and f_K'(p): the shock branch (eq. 4.6) for p > p_K, else the rarefaction branch
/// (eq. 4.7); both are computed and one is selected, so that the SIMD loops have no branch.
[[gnu::always_inline]] inline void side_function(double p, double p_k, const SideConstants& k, double beta,
                          double& value, double& derivative) {
  const double inv_sum = 1.0 / (p + k.shock_b);
  const double root = std::sqrt(k.shock_a * inv_sum);
  const double jump = p - p_k;
  // The rarefaction branch is only used for p <= p_K; the clamp keeps the unused lanes finite
  // and the log's argument a normal number.
  const double ratio = std::clamp(p * k.inv_pressure, 1e-300, 1.0);
  const double z = exp_nonpositive(beta * log_positive_normal(ratio));
  // Both branches evaluated unconditionally, then selected: GCC does not speculate a division
  // out of a conditional arm (it might trap), which would leave a branch and no vectorisation.
  const double shock_value = jump * root, shock_derivative = root * (1.0 - 0.5 * jump * inv_sum);
  const double rarefaction_value = k.rarefaction_scale * (z - 1.0);
  const double rarefaction_derivative = k.rarefaction_slope * z / ratio;
  const bool shock = p > p_k;
  value = shock ? shock_value : rarefaction_value;
  derivative = shock ? shock_derivative : rarefaction_derivative;
}

/// The adaptive initial guess, sec. 9.5.1, as riemann/exact.cpp: PVRS where the data are smooth,
/// else TRRS (two rarefactions, when p_PVRS < p_min) or TSRS (two shocks at p_PVRS); half the
/// sum of the pressures if that is not a positive number. In two parts, so that the batch
/// computes the costly TRRS and TSRS (three powers, two roots) only for the few problems that are
/// not smooth: pvrs_guess for every problem, rough_guess for the others.
[[gnu::always_inline]] [[nodiscard]] inline double pvrs_guess(double rho_l, double u_l, double p_l,
                                                              double rho_r, double u_r, double p_r,
                                                              const SideConstants& l,
                                                              const SideConstants& r, bool& smooth) {
  const double du = u_r - u_l;
  const double p_min = std::min(p_l, p_r), p_max = std::max(p_l, p_r);
  const double pvrs = std::max(
      0.0, 0.5 * (p_l + p_r) - 0.125 * du * (rho_l + rho_r) * (l.sound_speed + r.sound_speed));
  smooth = (p_max <= 2.0 * p_min) & (p_min <= pvrs) & (pvrs <= p_max);
  return pvrs;  // positive and finite where smooth: p_min > 0
}

/// The guess of a problem that pvrs_guess found not smooth.
[[gnu::always_inline]] [[nodiscard]] inline double rough_guess(double u_l, double p_l, double u_r,
                                                               double p_r, double pvrs,
                                                               const SideConstants& l,
                                                               const SideConstants& r,
                                                               const GammaConstants& g) {
  const double du = u_r - u_l;
  const double p_min = std::min(p_l, p_r);
  const double numerator = l.sound_speed + r.sound_speed - 0.5 * (g.gamma - 1.0) * du;
  const double denominator =
      l.sound_speed * power(l.inv_pressure, g.beta) + r.sound_speed * power(r.inv_pressure, g.beta);
  const double trrs = power(std::max(numerator / denominator, 1e-300), g.inv_beta);
  const double g_l = std::sqrt(l.shock_a / (l.shock_b + pvrs));
  const double g_r = std::sqrt(r.shock_a / (r.shock_b + pvrs));
  const double tsrs = (g_l * p_l + g_r * p_r - du) / (g_l + g_r);
  const double guess = pvrs < p_min ? trrs : tsrs;
  const bool usable = (guess > 0.0) & (guess <= std::numeric_limits<double>::max());
  return usable ? guess : 0.5 * (p_l + p_r);
}

/// The whole guess of one problem.
[[gnu::always_inline]] [[nodiscard]] inline double initial_guess(double rho_l, double u_l, double p_l, double rho_r,
                                          double u_r, double p_r, const SideConstants& l,
                                          const SideConstants& r, const GammaConstants& g) {
  bool smooth = false;
  const double pvrs = pvrs_guess(rho_l, u_l, p_l, rho_r, u_r, p_r, l, r, smooth);
  return smooth ? pvrs : rough_guess(u_l, p_l, u_r, p_r, pvrs, l, r, g);
}

/// One Newton step on lane data, from p: returns the next iterate and the new status.
/// Converged when the step is below kConvergedStep relative: the iteration converges
/// quadratically (f is monotone and concave; |f'' / 2 f'| p is below about 1 on both branches),
/// so the error of the next iterate is about the square of the step, below
/// kRelativeTolerance, and it is the answer; its u* (eq. 4.9) is the u* of the point evaluated,
/// from the values f_K(p) in hand, carried to the next iterate by the derivatives in hand, with
/// an error of the same order. The evaluation that a stop on a step below kRelativeTolerance
/// (riemann/exact.cpp) and a separate u* pass would add is saved.
struct NewtonStep {
  double pressure;  ///< the next iterate (the answer once converged)
  double velocity;  ///< u* at the next iterate (meaningful once converged)
  double status;    ///< kIterating, kConverged or kFullSolver
};
// Returned by value, not through reference arguments: `omp simd` gives a local whose address
// is taken a per-lane array in memory, which GCC 12 then fails to vectorise.
[[gnu::always_inline]] [[nodiscard]] inline NewtonStep newton_step(double p, double u_l,
                                                                   double u_r, double p_l,
                                                                   double p_r,
                                                                   const SideConstants& l,
                                                                   const SideConstants& r,
                                                                   double beta) {
  double value_l, derivative_l, value_r, derivative_r;
  side_function(p, p_l, l, beta, value_l, derivative_l);
  side_function(p, p_r, r, beta, value_r, derivative_r);
  double next = p - (value_l + value_r + (u_r - u_l)) / (derivative_l + derivative_r);
  const bool finite = std::abs(next) <= std::numeric_limits<double>::max();  // false for NaN
  next = next <= 0.0 ? 0.5 * p : next;
  const double relative_change = 2.0 * std::abs(next - p) / (next + p);
  const bool converged = finite & (relative_change < kConvergedStep);
  const double u_evaluated = 0.5 * (u_l + u_r) + 0.5 * (value_r - value_l);
  const double u_next = u_evaluated + 0.5 * (derivative_r - derivative_l) * (next - p);
  return {finite ? next : p, u_next, !finite ? kFullSolver : converged ? kConverged : kIterating};
}

/// No vacuum state and no vacuum generated (eq. 4.40): the Newton path applies.
[[gnu::always_inline]] [[nodiscard]] inline bool newton_applies(double rho_l, double u_l, double rho_r, double u_r,
                                         const SideConstants& l, const SideConstants& r,
                                         const GammaConstants& g) {
  // & rather than &&: no branch in the SIMD loop.
  return (rho_l > 0.0) & (rho_r > 0.0) &
         (g.rarefaction * (l.sound_speed + r.sound_speed) > u_r - u_l);
}

}  // namespace pair_riemann_detail

/// (p*, u*) of one Riemann problem, by the batch's lane code (for gsph_pair and the tests).
[[nodiscard]] inline StarState pair_exact_star_state(const RiemannState& left,
                                                     const RiemannState& right,
                                                     const GammaConstants& g) {
  using namespace pair_riemann_detail;
  const double rho_l = left.density, u_l = left.normal_velocity, p_l = left.pressure;
  const double rho_r = right.density, u_r = right.normal_velocity, p_r = right.pressure;
  if (!(rho_l > 0.0) || !(rho_r > 0.0)) return exact_star_state(left, right, g.gamma);
  const SideConstants l = side_constants(rho_l, p_l, g), r = side_constants(rho_r, p_r, g);
  if (!newton_applies(rho_l, u_l, rho_r, u_r, l, r, g)) {
    return exact_star_state(left, right, g.gamma);
  }
  double p = initial_guess(rho_l, u_l, p_l, rho_r, u_r, p_r, l, r, g);
  for (int iteration = 0; iteration < kMaxNewtonIterations; ++iteration) {
    const NewtonStep step = newton_step(p, u_l, u_r, p_l, p_r, l, r, g.beta);
    if (step.status == kConverged) return {step.pressure, step.velocity};
    if (step.status == kFullSolver) break;
    p = step.pressure;
  }
  return exact_star_state(left, right, g.gamma);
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

  void solve(const GammaConstants& g);

  [[nodiscard]] StarState star(std::size_t k) const { return {p_[k], u_[k]}; }

 private:
  void grow();

  std::size_t size_ = 0;
  std::vector<double> rho_l_, u_l_, p_l_, rho_r_, u_r_, p_r_;        // the problems
  /// Side constants, one array per member (SoA, so the SIMD loops load them contiguously).
  struct SideArrays {
    std::vector<double> sound_speed, shock_a, shock_b, rarefaction_scale, rarefaction_slope,
        inv_pressure;
    void resize(std::size_t n) {
      for (auto* a : {&sound_speed, &shock_a, &shock_b, &rarefaction_scale, &rarefaction_slope,
                      &inv_pressure}) {
        a->resize(n);
      }
    }
  };
  struct SidePointers {
    double *sound_speed, *shock_a, *shock_b, *rarefaction_scale, *rarefaction_slope, *inv_pressure;
    explicit SidePointers(SideArrays& a)
        : sound_speed(a.sound_speed.data()),
          shock_a(a.shock_a.data()),
          shock_b(a.shock_b.data()),
          rarefaction_scale(a.rarefaction_scale.data()),
          rarefaction_slope(a.rarefaction_slope.data()),
          inv_pressure(a.inv_pressure.data()) {}
    [[gnu::always_inline]] void store(long k, const pair_riemann_detail::SideConstants& c) const {
      sound_speed[k] = c.sound_speed, shock_a[k] = c.shock_a, shock_b[k] = c.shock_b;
      rarefaction_scale[k] = c.rarefaction_scale, rarefaction_slope[k] = c.rarefaction_slope;
      inv_pressure[k] = c.inv_pressure;
    }
    [[gnu::always_inline]] pair_riemann_detail::SideConstants load(long k) const {
      return {sound_speed[k],       shock_a[k],           shock_b[k],
              rarefaction_scale[k], rarefaction_slope[k], inv_pressure[k]};
    }
  };
  SideArrays left_, right_;              // the problems' side constants
  std::vector<double> p_, u_, status_;  // the answers
  /// A subset of the problems (the rough guesses, the lanes still iterating) copied into
  /// contiguous arrays: AVX2 has no scatter, so a loop that stores through a list of lanes
  /// stays scalar, while one over packed lanes vectorises.
  struct Packed {
    std::vector<std::uint32_t> lane;  ///< the problem each packed slot holds
    std::vector<double> p, u_l, u_r, p_l, p_r, u, status;
    SideArrays left, right;
    void resize(std::size_t n) {
      lane.resize(n);
      for (auto* a : {&p, &u_l, &u_r, &p_l, &p_r, &u, &status}) a->resize(n);
      left.resize(n);
      right.resize(n);
    }
  };
  Packed packed_;
  /// Copies problem k (with its current pressure) into packed slot a.
  void pack(long a, long k);
  /// Moves packed slot from to slot to (to <= from).
  void repack(long to, long from);
};

inline void PairRiemannBatch::grow() {
  const std::size_t n = std::max<std::size_t>(256, 2 * rho_l_.size());
  for (std::vector<double>* a : {&rho_l_, &u_l_, &p_l_, &rho_r_, &u_r_, &p_r_, &p_, &u_, &status_}) {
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
  q.p[a] = p_[k], q.u_l[a] = u_l_[k], q.u_r[a] = u_r_[k], q.p_l[a] = p_l_[k], q.p_r[a] = p_r_[k];
  packed_left.store(a, left.load(k));
  packed_right.store(a, right.load(k));
}

inline void PairRiemannBatch::repack(long to, long from) {
  Packed& q = packed_;
  const SidePointers left(q.left), right(q.right);
  q.lane[to] = q.lane[from];
  q.p[to] = q.p[from], q.u_l[to] = q.u_l[from], q.u_r[to] = q.u_r[from];
  q.p_l[to] = q.p_l[from], q.p_r[to] = q.p_r[from];
  left.store(to, left.load(from));
  right.store(to, right.load(from));
}

inline void PairRiemannBatch::solve(const GammaConstants& gas) {
  using namespace pair_riemann_detail;
  // A local copy: loads through the reference inside the SIMD loops (which store doubles) are
  // not loop invariant to GCC, and those loops stayed scalar.
  const GammaConstants g = gas;
  const double beta = g.beta;
  const long n = static_cast<long>(size_);
  const double *rho_l = rho_l_.data(), *u_l = u_l_.data(), *p_l = p_l_.data();
  const double *rho_r = rho_r_.data(), *u_r = u_r_.data(), *p_r = p_r_.data();
  const SidePointers left(left_), right(right_);
  double *p = p_.data(), *u = u_.data(), *status = status_.data();
  // 1. Side constants, the vacuum test and the initial guess: PVRS for every problem, then
  //    TRRS / TSRS for the few that are not smooth (most GSPH pairs are neighbours in a smooth
  //    flow: 94 % in sod-sph), packed as the iterations below are.
  double* smooth = u_.data();  // u* is written only at step 3: scratch until then
#pragma omp simd
  for (long k = 0; k < n; ++k) {
    const SideConstants l = side_constants(rho_l[k], p_l[k], g);
    const SideConstants r = side_constants(rho_r[k], p_r[k], g);
    left.store(k, l), right.store(k, r);
    const bool newton = newton_applies(rho_l[k], u_l[k], rho_r[k], u_r[k], l, r, g);
    status[k] = newton ? kIterating : kFullSolver;
    bool is_smooth = false;
    p[k] = pvrs_guess(rho_l[k], u_l[k], p_l[k], rho_r[k], u_r[k], p_r[k], l, r, is_smooth);
    smooth[k] = is_smooth ? 1.0 : 0.0;
  }
  Packed& q = packed_;
  long rough = 0;
  for (long k = 0; k < n; ++k) {
    if (smooth[k] == 0.0) pack(rough++, k);
  }
  {
    const SidePointers packed_left(q.left), packed_right(q.right);
#pragma omp simd
    for (long a = 0; a < rough; ++a) {
      q.p[a] = rough_guess(q.u_l[a], q.p_l[a], q.u_r[a], q.p_r[a], q.p[a], packed_left.load(a),
                           packed_right.load(a), g);
    }
  }
  for (long a = 0; a < rough; ++a) p[q.lane[a]] = q.p[a];
  // 2. Newton iterations until every lane has converged or left for the full solver. The first
  //    runs over every lane; the later ones only over the lanes still iterating, packed
  //    (most problems converge in a few steps, a few take more: iterating every lane until the
  //    slowest is done spent most of the solver's time on finished lanes).
#pragma omp simd
  for (long k = 0; k < n; ++k) {
    const NewtonStep s =
        newton_step(p[k], u_l[k], u_r[k], p_l[k], p_r[k], left.load(k), right.load(k), beta);
    const bool active = status[k] == kIterating;
    p[k] = active ? s.pressure : p[k];
    u[k] = s.velocity;  // meaningful once converged
    status[k] = active ? s.status : status[k];
  }
  long count = 0;
  for (long k = 0; k < n; ++k) {
    if (status[k] == kIterating) pack(count++, k);
  }
  for (int iteration = 1; iteration < kMaxNewtonIterations && count > 0; ++iteration) {
    // Each lane does exactly the operations of the full loop above: the same bits.
    const SidePointers packed_left(q.left), packed_right(q.right);
#pragma omp simd
    for (long a = 0; a < count; ++a) {
      const NewtonStep s = newton_step(q.p[a], q.u_l[a], q.u_r[a], q.p_l[a], q.p_r[a],
                                       packed_left.load(a), packed_right.load(a), beta);
      q.status[a] = s.status;
      q.p[a] = s.pressure;
      q.u[a] = s.velocity;
    }
    long still = 0;
    for (long a = 0; a < count; ++a) {
      if (q.status[a] == kIterating) {
        repack(still++, a);
        continue;
      }
      const std::uint32_t k = q.lane[a];
      p[k] = q.p[a], u[k] = q.u[a], status[k] = q.status[a];
    }
    count = still;
  }
  // 3. The rest (vacuum, no convergence) by the full solver, one at a time.
  for (long k = 0; k < n; ++k) {
    if (status[k] == kConverged) continue;
    const StarState s = exact_star_state({rho_l[k], u_l[k], 0.0, p_l[k]},
                                         {rho_r[k], u_r[k], 0.0, p_r[k]}, g.gamma);
    p[k] = s.pressure, u[k] = s.velocity;
  }
}

}  // namespace blast::sph
