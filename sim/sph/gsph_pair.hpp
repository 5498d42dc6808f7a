// One GSPH particle pair as a pure function (Inutsuka 2002; Puri & Ramachandran 2014, sec. 2.4;
// Myers et al. 2024, Eqs. 17-18, 21; the pair loop of ../shared/reference/gsph-scheme-notes.md).
// Particle j is the left state, i the right; e = x_ij / r points from j to i, ds = r.
//   1. Normal velocities v_L = v_j . e, v_R = v_i . e; slopes along e of rho, p and v . e.
//   2. Monotonicity: first order (no slopes), I02 (velocity slopes dropped at extrema, all
//      slopes dropped where min(c_i, c_j) < 3 (v_L - v_R)), or IwIn (each slope limited by
//      S(dq, delta, 2 delta - dq), S = sign min(2|a|, |b|, 2|c|) if the signs agree, else 0).
//   3. Reconstruction at the midpoint (s* = 0), shifted back half a sound crossing for second
//      order in time: q_L = q_j + slope_j (ds - c_j dt) / 2, q_R = q_i - slope_i (ds - c_i dt) / 2;
//      a non-positive density or pressure falls back to the particle value (and is counted).
//   4. (p*, u*) from the exact solver (pair_riemann.hpp: the FVM's method, cheaper) or HLLC, in a
//      canonical orientation of the pair (see pair_star_state). Equal pressures and normal
//      velocities (uniform gas, a bare contact) are answered directly: {p, u} is the exact
//      solution, and it is what the exact solver returns bit for bit.
//   5. Specific volume: linear, C = (1/rho_i - 1/rho_j) / ds, D = (1/rho_i + 1/rho_j) / 2,
//      V^2(h) = h^2 C^2 / 4 + D^2; or delta, V^2 = 1 / rho^2.
//   6. G = V^2(h_i) grad_i W(r, h_i) + V^2(h_j) grad_i W(r, h_j). We use h, as PySPH (the paper's
//      code) does, not the sqrt(2) h of Inutsuka's Gaussian convolution printed in Eq. 17.
//      dv_i/dt = -sum_j m_j p* G (Eq. 17); dE_i/dt = -sum_j m_j p* v* . G with v* = u* e, E the
//      specific total energy (Eq. 18 with the work of the particle's own velocity moved into
//      the integrator).
//   7. Conduction (Eq. 21): H = g1 h c + g2 h^2 (|div v| - div v); de_i/dt gets
//      sum_j m_j (H_i + H_j)(e_i - e_j) x_ij . grad_i W(r, hbar) / (rhobar (r^2 + 0.01 hbar^2)).
// Swapping i and j negates every output bit for bit (the test checks it): each step is written
// so that it only uses operations that are exact under the swap (negation, commutative sums).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <type_traits>

#include "riemann/exact.hpp"
#include "riemann/hllc.hpp"
#include "sph/pair_riemann.hpp"
#include "sph/particles.hpp"
#include "sph/sph_params.hpp"

namespace blast::sph {

/// What the pair loop reads of one particle.
struct PairParticle {
  double x, y, vx, vy;
  double density, pressure, sound_speed, energy, h, div_v;
  double grad_rho_x, grad_rho_y, grad_p_x, grad_p_y;
  double grad_vx_x, grad_vx_y, grad_vy_x, grad_vy_y;
};

/// The arrays pair_particle() reads, as plain pointers: inside a SIMD loop the compiler cannot
/// tell that stores to other arrays leave a std::vector's own pointer alone.
struct PairFields {
  const double *x, *y, *vx, *vy, *density, *pressure, *sound_speed, *energy, *h, *div_v;
  const double *grad_rho_x, *grad_rho_y, *grad_p_x, *grad_p_y;
  const double *grad_vx_x, *grad_vx_y, *grad_vy_x, *grad_vy_y;

  explicit PairFields(const ParticleArrays& p)
      : x(p.x.data()), y(p.y.data()), vx(p.vx.data()), vy(p.vy.data()),
        density(p.density.data()), pressure(p.pressure.data()),
        sound_speed(p.sound_speed.data()), energy(p.energy.data()), h(p.h.data()),
        div_v(p.div_v.data()), grad_rho_x(p.grad_rho_x.data()), grad_rho_y(p.grad_rho_y.data()),
        grad_p_x(p.grad_p_x.data()), grad_p_y(p.grad_p_y.data()), grad_vx_x(p.grad_vx_x.data()),
        grad_vx_y(p.grad_vx_y.data()), grad_vy_x(p.grad_vy_x.data()),
        grad_vy_y(p.grad_vy_y.data()) {}

  [[gnu::always_inline]] [[nodiscard]] PairParticle operator[](std::size_t k) const {
    return {x[k],          y[k],           vx[k],       vy[k],       density[k],
            pressure[k],   sound_speed[k], energy[k],   h[k],        div_v[k],
            grad_rho_x[k], grad_rho_y[k],  grad_p_x[k], grad_p_y[k], grad_vx_x[k],
            grad_vx_y[k],  grad_vy_x[k],   grad_vy_y[k]};
  }
};

[[nodiscard]] inline PairParticle pair_particle(const ParticleArrays& p, std::size_t k) {
  return PairFields(p)[k];
}

/// The scheme's choices and the step, fixed for one force evaluation.
struct PairScheme {
  SphMonotonicity monotonicity = SphMonotonicity::iwin;
  SphInterpolation interpolation = SphInterpolation::linear;
  RiemannSolverKind riemann = RiemannSolverKind::exact;
  GammaConstants gas{1.4};
  double g1 = 0.25, g2 = 0.5;
  double dt = 0.0;
};

/// What the pair exchanges; the loop applies it as
///   a_i -= m_j force, a_j += m_i force; ae_i += m_j (heat - work), ae_j -= m_i (heat - work).
struct PairExchange {
  double force_x = 0.0, force_y = 0.0;  ///< p* G
  double work = 0.0;                    ///< p* v* . G
  double heat = 0.0;                    ///< the conduction term per unit m_j
  bool fallback = false;                ///< a reconstructed density or pressure was reset
};

/// S(a, b, c) of Iwasaki & Inutsuka (2011): sign min(2|a|, |b|, 2|c|) if a, b, c share a sign.
[[gnu::always_inline]] [[nodiscard]] inline double iwin_limit(double a, double b, double c) {
  // Written without branches (& not &&, selects not returns), for the SIMD pair loop.
  const bool positive = (a > 0.0) & (b > 0.0) & (c > 0.0);
  const bool negative = (a < 0.0) & (b < 0.0) & (c < 0.0);
  const double magnitude = std::min(std::min(2.0 * std::abs(a), std::abs(b)), 2.0 * std::abs(c));
  return positive ? magnitude : negative ? -magnitude : 0.0;
}

/// Slopes along e at one particle of the pair.
struct PairSlopes {
  double density, pressure, velocity;
};

[[gnu::always_inline]] [[nodiscard]] inline PairSlopes iwin_slopes(PairSlopes raw, double d_rho, double d_p, double d_v,
                                            double ds) {
  auto limit = [ds](double slope, double jump) {
    const double delta = slope * ds;
    return iwin_limit(jump, delta, 2.0 * delta - jump) / ds;
  };
  return {limit(raw.density, d_rho), limit(raw.pressure, d_p), limit(raw.velocity, d_v)};
}

/// The pair's Riemann problem as it is solved. The problem and its mirror image (left and right
/// swapped, velocities negated) have the same solution with u* negated; solving always the one
/// of the two in a canonical orientation makes that hold bit for bit, whatever the solver's own
/// rounding (HLLC's is not mirror-exact). Equal pressures and normal velocities need no solver.
struct OrientedProblem {
  RiemannState left, right;  ///< canonical orientation
  bool mirrored = false;     ///< u* of the pair is -u* of (left, right)
  bool trivial = false;      ///< p_L = p_R and u_L = u_R: the star state is {p, u} (of the pair)
};

[[gnu::always_inline]] [[nodiscard]] inline OrientedProblem orient(const RiemannState& left,
                                                                  const RiemannState& right) {
  const bool trivial =
      (left.pressure == right.pressure) & (left.normal_velocity == right.normal_velocity);
  // Compare the left state with the mirrored right state, (p, rho, u) lexicographically.
  // (Written as and/or of comparisons: GCC cannot vectorise a select between two masks.)
  const bool p_differs = left.pressure != right.pressure;
  const bool rho_differs = left.density != right.density;
  const bool canonical =
      (p_differs & (left.pressure < right.pressure)) |
      (!p_differs & rho_differs & (left.density < right.density)) |
      (!p_differs & !rho_differs & (left.normal_velocity <= -right.normal_velocity));
  const bool mirror = !trivial & !canonical;
  // Selects rather than returns: the SIMD pair loop must not branch.
  return {{mirror ? right.density : left.density,
           mirror ? -right.normal_velocity : left.normal_velocity, 0.0,
           mirror ? right.pressure : left.pressure},
          {mirror ? left.density : right.density,
           mirror ? -left.normal_velocity : right.normal_velocity, 0.0,
           mirror ? left.pressure : right.pressure},
          mirror,
          trivial};
}

/// The pair's star state from the solution of its oriented problem.
[[nodiscard]] inline StarState pair_star(const OrientedProblem& problem, StarState solved) {
  if (problem.trivial) return {problem.left.pressure, problem.left.normal_velocity};
  return problem.mirrored ? StarState{solved.pressure, -solved.velocity} : solved;
}

[[nodiscard]] inline StarState solve_oriented(const OrientedProblem& problem,
                                              RiemannSolverKind solver, const GammaConstants& gas) {
  if (problem.trivial) return {};
  return solver == RiemannSolverKind::exact
             ? pair_exact_star_state(problem.left, problem.right, gas)
             : hllc_star_state(problem.left, problem.right, gas.gamma);
}

/// The star state of the pair's Riemann problem (left: j, right: i).
[[nodiscard]] inline StarState pair_star_state(const RiemannState& left, const RiemannState& right,
                                               RiemannSolverKind solver,
                                               const GammaConstants& gas) {
  const OrientedProblem problem = orient(left, right);
  return pair_star(problem, solve_oriented(problem, solver, gas));
}

/// Calls f(std::integral_constant<SphMonotonicity, m>{}) for the scheme's monotonicity m.
template <class F>
decltype(auto) with_monotonicity(SphMonotonicity m, F&& f) {
  using M = SphMonotonicity;
  switch (m) {
    case M::first_order:
      return f(std::integral_constant<M, M::first_order>{});
    case M::i02:
      return f(std::integral_constant<M, M::i02>{});
    default:
      return f(std::integral_constant<M, M::iwin>{});
  }
}

/// Steps 1-3: the pair's reconstructed Riemann problem along e, oriented. (This and the helpers
/// above are forced inline: the force loop calls them in a SIMD loop over pairs.)
struct PairProblem {
  OrientedProblem problem;
  bool fallback = false;  ///< a reconstructed density or pressure was reset
  bool coincident = false;  ///< r = 0: no interaction
};

/// The monotonicity is a template parameter so that the SIMD pair loop has no switch in it.
template <SphMonotonicity Monotonicity>
[[gnu::always_inline]] [[nodiscard]] inline PairProblem pair_problem(const PairParticle& i,
                                                                     const PairParticle& j,
                                                                     const PairScheme& scheme) {
  const double dx = i.x - j.x, dy = i.y - j.y;  // x_ij
  const double r2 = dx * dx + dy * dy;
  // Coincident particles exert no force (grad W = 0); their problem below is not a number and
  // the callers drop it. (No early return: the SIMD pair loop must not branch.)
  const bool coincident = r2 == 0.0;
  const double r = std::sqrt(r2);
  const double ex = dx / r, ey = dy / r;

  // 1. Normal velocities and slopes along e.
  const double v_left = j.vx * ex + j.vy * ey;
  const double v_right = i.vx * ex + i.vy * ey;
  auto slopes_of = [ex, ey](const PairParticle& k) {
    return PairSlopes{
        k.grad_rho_x * ex + k.grad_rho_y * ey, k.grad_p_x * ex + k.grad_p_y * ey,
        ex * ex * k.grad_vx_x + ex * ey * (k.grad_vx_y + k.grad_vy_x) + ey * ey * k.grad_vy_y};
  };
  PairSlopes si = slopes_of(i), sj = slopes_of(j);

  // 2. Monotonicity.
  if constexpr (Monotonicity == SphMonotonicity::first_order) {
    si = sj = {0.0, 0.0, 0.0};
  } else if constexpr (Monotonicity == SphMonotonicity::i02) {
    const bool extremum = si.velocity * sj.velocity < 0.0;
    si.velocity = extremum ? 0.0 : si.velocity;
    sj.velocity = extremum ? 0.0 : sj.velocity;
    const bool strong = std::min(i.sound_speed, j.sound_speed) < 3.0 * (v_left - v_right);
    si = strong ? PairSlopes{0.0, 0.0, 0.0} : si;
    sj = strong ? PairSlopes{0.0, 0.0, 0.0} : sj;
  } else {
    const double d_rho = i.density - j.density, d_p = i.pressure - j.pressure;
    const double d_v = v_right - v_left;
    si = iwin_slopes(si, d_rho, d_p, d_v, r);
    sj = iwin_slopes(sj, d_rho, d_p, d_v, r);
  }

  // 3. Reconstruction to the midpoint, half a sound crossing back.
  const double lever_j = 0.5 * (r - j.sound_speed * scheme.dt);
  const double lever_i = 0.5 * (r - i.sound_speed * scheme.dt);
  RiemannState left{j.density + sj.density * lever_j, v_left + sj.velocity * lever_j, 0.0,
                    j.pressure + sj.pressure * lever_j};
  RiemannState right{i.density - si.density * lever_i, v_right - si.velocity * lever_i, 0.0,
                     i.pressure - si.pressure * lever_i};
  const bool reset_rho_l = !(left.density > 0.0), reset_rho_r = !(right.density > 0.0);
  const bool reset_p_l = !(left.pressure > 0.0), reset_p_r = !(right.pressure > 0.0);
  left.density = reset_rho_l ? j.density : left.density;
  right.density = reset_rho_r ? i.density : right.density;
  left.pressure = reset_p_l ? j.pressure : left.pressure;
  right.pressure = reset_p_r ? i.pressure : right.pressure;
  const bool fallback = reset_rho_l | reset_rho_r | reset_p_l | reset_p_r;
  return {orient(left, right), fallback, coincident};
}

/// Steps 5-7: what the pair exchanges, given the star state of its Riemann problem (step 4).
// Forced inline: the force loop calls it in a SIMD loop over pairs.
template <class Kernel>
[[gnu::always_inline]] [[nodiscard]] inline PairExchange pair_exchange(const PairParticle& i, const PairParticle& j,
                                         const PairScheme& scheme, StarState star) {
  PairExchange out;
  const double dx = i.x - j.x, dy = i.y - j.y;  // x_ij
  const double r2 = dx * dx + dy * dy;
  if (r2 == 0.0) return out;
  const double r = std::sqrt(r2);
  const double ex = dx / r, ey = dy / r;

  // 5. Specific-volume interpolation.
  double volume2_i, volume2_j;
  if (scheme.interpolation == SphInterpolation::linear) {
    const double slope = (1.0 / i.density - 1.0 / j.density) / r;
    const double mean = 0.5 * (1.0 / i.density + 1.0 / j.density);
    volume2_i = 0.25 * i.h * i.h * slope * slope + mean * mean;
    volume2_j = 0.25 * j.h * j.h * slope * slope + mean * mean;
  } else {
    volume2_i = 1.0 / (i.density * i.density);
    volume2_j = 1.0 / (j.density * j.density);
  }

  // 6. Momentum and energy exchange.
  const double f_i = Kernel::eval(r2, 1.0 / i.h).f, f_j = Kernel::eval(r2, 1.0 / j.h).f;
  const double g_scale = volume2_i * f_i + volume2_j * f_j;
  const double gx = dx * g_scale, gy = dy * g_scale;
  out.force_x = star.pressure * gx;
  out.force_y = star.pressure * gy;
  const double vstar_x = star.velocity * ex, vstar_y = star.velocity * ey;
  out.work = star.pressure * (vstar_x * gx + vstar_y * gy);

  // 7. Conduction.
  if (scheme.g1 != 0.0 || scheme.g2 != 0.0) {
    auto coefficient = [&scheme](const PairParticle& k) {
      return scheme.g1 * k.h * k.sound_speed +
             scheme.g2 * k.h * k.h * (std::abs(k.div_v) - k.div_v);
    };
    const double h_mean = 0.5 * (i.h + j.h), rho_mean = 0.5 * (i.density + j.density);
    const double f_mean = Kernel::eval(r2, 1.0 / h_mean).f;
    out.heat = (coefficient(i) + coefficient(j)) * (i.energy - j.energy) * (r2 * f_mean) /
               (rho_mean * (r2 + 0.01 * h_mean * h_mean));
  }
  return out;
}

/// The whole pair, steps 1-7 (the force loop runs the same steps with step 4 batched).
template <class Kernel>
[[nodiscard]] PairExchange gsph_pair(const PairParticle& i, const PairParticle& j,
                                     const PairScheme& scheme) {
  const PairProblem p = with_monotonicity(scheme.monotonicity, [&](auto monotonicity) {
    return pair_problem<decltype(monotonicity)::value>(i, j, scheme);
  });
  if (p.coincident) return {};
  const StarState star = pair_star(p.problem, solve_oriented(p.problem, scheme.riemann, scheme.gas));
  PairExchange out = pair_exchange<Kernel>(i, j, scheme, star);
  out.fallback = p.fallback;
  return out;
}

}  // namespace blast::sph
