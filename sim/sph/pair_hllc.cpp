// See pair_hllc.hpp.
#include "sph/pair_hllc.hpp"

#include <algorithm>
#include <cstdint>

#include "riemann/hllc.hpp"
#include "riemann/hllc_lanes.hpp"

namespace blast::sph {

void hllc_star_states(const PairRiemannBatch::Problems& batch, long lanes, double gamma,
                      double* star_p, double* star_u) {
  constexpr long kChunk = 64;  // the deferred flags of a chunk live on the stack
  const PairRiemannBatch::Problems q = batch;  // a local: the stores cannot alias its pointers
  for (long chunk = 0; chunk < lanes; chunk += kChunk) {
    const long chunk_end = std::min(chunk + kChunk, lanes);
    std::int64_t deferred[kChunk];  // 64-bit like the doubles, for the vectoriser
    double left_speeds[kChunk], right_speeds[kChunk];
    std::int64_t any_deferred = 0;
#pragma omp simd reduction(| : any_deferred)
    for (long k = chunk; k < chunk_end; ++k) {
      const hllc_lanes::Fan fan = hllc_lanes::pvrs_or_two_shock_fan(
          q.rho_l[k], q.u_l[k], q.p_l[k], q.rho_r[k], q.u_r[k], q.p_r[k], gamma);
      left_speeds[k - chunk] = fan.left_speed;
      right_speeds[k - chunk] = fan.right_speed;
      deferred[k - chunk] = fan.defer;
      any_deferred |= fan.defer;
    }
#pragma omp simd
    for (long k = chunk; k < chunk_end; ++k) {
      const double contact =
          hllc_lanes::contact_speed(q.rho_l[k], q.u_l[k], q.p_l[k], q.rho_r[k], q.u_r[k],
                                    q.p_r[k], left_speeds[k - chunk], right_speeds[k - chunk]);
      star_p[k] = hllc_lanes::star_pressure(q.rho_l[k], q.u_l[k], q.p_l[k],
                                            left_speeds[k - chunk], contact);
      star_u[k] = contact;
    }
    if (any_deferred == 0) continue;
    for (long k = chunk; k < chunk_end; ++k) {
      if (deferred[k - chunk] == 0) continue;
      const StarState s = hllc_star_state({q.rho_l[k], q.u_l[k], 0.0, q.p_l[k]},
                                          {q.rho_r[k], q.u_r[k], 0.0, q.p_r[k]}, gamma);
      star_p[k] = s.pressure, star_u[k] = s.velocity;
    }
  }
}

}  // namespace blast::sph
