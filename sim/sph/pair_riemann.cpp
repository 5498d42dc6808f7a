// PairRiemannBatch::solve_with (see pair_riemann.hpp), compiled here once for the exponents the
// batch dispatches on.
#include "sph/pair_riemann.hpp"

namespace blast::sph {

template <int N>
void PairRiemannBatch::solve_with(const GammaConstants& gas) {
  using namespace pair_riemann_detail;
  // A local copy: loads through the reference inside the SIMD loops (which store doubles) are
  // not loop invariant to GCC, and those loops stayed scalar.
  const GammaConstants g = gas;
  const double n_exponent = g.inv_beta;
  const long n = static_cast<long>(size_);
  const double *rho_l = rho_l_.data(), *u_l = u_l_.data(), *p_l = p_l_.data();
  const double *rho_r = rho_r_.data(), *u_r = u_r_.data(), *p_r = p_r_.data();
  const SidePointers left(left_), right(right_);
  double *w = w_.data(), *p = p_.data(), *u = u_.data(), *status = status_.data();
  // 1. Side constants, the vacuum test and the start: TRRS's w for every problem, TSRS's for
  //    the few where PVRS sees a strong shock, packed as the iterations below are. (u* is
  //    written only at step 3, p at step 4: scratch until then.)
  double* strong = u_.data();
  double* pvrs = p_.data();
#pragma omp simd
  for (long k = 0; k < n; ++k) {
    const SideConstants l = side_constants(rho_l[k], p_l[k], g);
    const SideConstants r = side_constants(rho_r[k], p_r[k], g);
    left.store(k, l), right.store(k, r);
    const bool newton = newton_applies(rho_l[k], u_l[k], rho_r[k], u_r[k], l, r, g);
    status[k] = newton ? kIterating : kFullSolver;
    bool smooth = false;
    pvrs[k] = pvrs_estimate(rho_l[k], u_l[k], p_l[k], rho_r[k], u_r[k], p_r[k], l, r, smooth);
    strong[k] = strong_shock(p_l[k], p_r[k], pvrs[k], smooth) ? 1.0 : 0.0;
    w[k] = trrs_w(u_l[k], u_r[k], l, r, g);
  }
  Packed& q = packed_;
  long shocks = 0;
  for (long k = 0; k < n; ++k) {
    if (strong[k] != 0.0) {
      pack(shocks, k);
      q.u[shocks++] = pvrs[k];  // q.u: scratch here
    }
  }
  {
    const SidePointers packed_left(q.left), packed_right(q.right);
#pragma omp simd
    for (long a = 0; a < shocks; ++a) {
      q.w[a] = tsrs_w(q.u_l[a], q.p_l[a], q.u_r[a], q.p_r[a], q.u[a], packed_left.load(a),
                      packed_right.load(a), g, q.w[a]);
    }
  }
  for (long a = 0; a < shocks; ++a) w[q.lane[a]] = q.w[a];
  // 2. Newton iterations until every lane has converged or left for the full solver. The first
  //    runs over every lane; the later ones only over the lanes still iterating, packed
  //    (most problems converge in a few steps, a few take more: iterating every lane until the
  //    slowest is done spent most of the solver's time on finished lanes).
#pragma omp simd
  for (long k = 0; k < n; ++k) {
    const NewtonStep s = newton_step<N>(w[k], u_l[k], u_r[k], p_l[k], p_r[k], left.load(k),
                                        right.load(k), n_exponent);
    const bool active = status[k] == kIterating;
    w[k] = active ? s.w : w[k];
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
      const NewtonStep s = newton_step<N>(q.w[a], q.u_l[a], q.u_r[a], q.p_l[a], q.p_r[a],
                                          packed_left.load(a), packed_right.load(a), n_exponent);
      q.status[a] = s.status;
      q.w[a] = s.w;
      q.u[a] = s.velocity;
    }
    long still = 0;
    for (long a = 0; a < count; ++a) {
      if (q.status[a] == kIterating) {
        repack(still++, a);
        continue;
      }
      const std::uint32_t k = q.lane[a];
      w[k] = q.w[a], u[k] = q.u[a], status[k] = q.status[a];
    }
    count = still;
  }
  // 3. The pressures of the converged iterates.
#pragma omp simd
  for (long k = 0; k < n; ++k) p[k] = pressure_of<N>(w[k], n_exponent).pressure;
  // 4. The rest (vacuum, no convergence) by the full solver, one at a time.
  for (long k = 0; k < n; ++k) {
    if (status[k] == kConverged) continue;
    const StarState s = exact_star_state({rho_l[k], u_l[k], 0.0, p_l[k]},
                                         {rho_r[k], u_r[k], 0.0, p_r[k]}, g.gamma);
    p[k] = s.pressure, u[k] = s.velocity;
  }
}

template void PairRiemannBatch::solve_with<7>(const GammaConstants&);
template void PairRiemannBatch::solve_with<5>(const GammaConstants&);
template void PairRiemannBatch::solve_with<0>(const GammaConstants&);

}  // namespace blast::sph
