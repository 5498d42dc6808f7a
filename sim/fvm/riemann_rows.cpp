// Row-wise Riemann fluxes; see riemann_rows.hpp.
//
// The HLLC row repeats, operation for operation, the part of riemann/hllc.cpp that nearly every
// face of a CTU sweep takes: the PVRS star-pressure estimate (Toro eq. 9.20) where it is trusted,
// pressure-based wave speeds (eqs. 10.59-10.61) that come out ordered (S_L < S_R), the contact
// speed (eq. 10.37) - these three from riemann/hllc_lanes.hpp, which GSPH's pair batches share -
// and the star fluxes (eqs. 10.38-10.39). Written with selects instead of early returns, the loop
// vectorises (square roots and divisions included: this file is compiled with -fno-math-errno).
// The faces that need the two-rarefaction or two-shock estimate, or whose fan inverts, are
// flagged and handed to hllc_flux, so they get its result by construction.
//
// Keep this in step with riemann/hllc.cpp: `fvm_bit_check hllc` compares the two on random
// states (tools/bench/fvm_bit_check.cpp).
#include "fvm/riemann_rows.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "riemann/exact.hpp"
#include "riemann/hllc.hpp"
#include "riemann/hllc_lanes.hpp"

namespace blast {
namespace {

/// rho E = p / (gamma - 1) + rho (u_n^2 + u_t^2) / 2, as make_side.
inline double side_total_energy(double density, double normal_velocity, double tangential_velocity,
                                double pressure, double gamma) {
  const double speed_squared =
      normal_velocity * normal_velocity + tangential_velocity * tangential_velocity;
  return pressure / (gamma - 1.0) + 0.5 * density * speed_squared;
}

/// Faces per chunk: the vector loop flags its deferred faces in a small array on the stack.
constexpr int kChunk = 64;

}  // namespace

void hllc_flux_row(const FaceStateRow& left_row, const FaceStateRow& right_row, int begin, int end,
                   double gamma, const FaceFluxRow& out_row) {
  // Local copies of the row views, so that their pointers stay in registers (through the
  // references GCC reloads them per iteration and falls back to gathers and scatters).
  const FaceStateRow left = left_row, right = right_row;
  const FaceFluxRow out = out_row;
  for (int chunk = begin; chunk < end; chunk += kChunk) {
    const int chunk_end = std::min(chunk + kChunk, end);
    std::int64_t deferred[kChunk];  // 64-bit like the doubles, for the vectoriser
    double left_speeds[kChunk], right_speeds[kChunk];
    std::int64_t any_deferred = 0;
    // Two loops per chunk, each with a shorter chain of square roots and divisions, so that more
    // faces are in flight at once. Plain scalars only: structs of the two sides would be selected
    // through memory and stop the vectoriser.
#pragma omp simd reduction(| : any_deferred)
    for (int i = chunk; i < chunk_end; ++i) {
      const hllc_lanes::Fan fan =
          hllc_lanes::common_fan(left.density[i], left.normal_velocity[i], left.pressure[i],
                                 right.density[i], right.normal_velocity[i], right.pressure[i],
                                 gamma);
      left_speeds[i - chunk] = fan.left_speed;
      right_speeds[i - chunk] = fan.right_speed;
      const bool defer = fan.defer;
      deferred[i - chunk] = defer;
      any_deferred |= defer;
    }
#pragma omp simd
    for (int i = chunk; i < chunk_end; ++i) {
      const double rho_l = left.density[i], u_l = left.normal_velocity[i];
      const double ut_l = left.tangential_velocity[i], p_l = left.pressure[i];
      const double rho_r = right.density[i], u_r = right.normal_velocity[i];
      const double ut_r = right.tangential_velocity[i], p_r = right.pressure[i];
      const double left_speed = left_speeds[i - chunk], right_speed = right_speeds[i - chunk];
      const double contact_speed =
          hllc_lanes::contact_speed(rho_l, u_l, p_l, rho_r, u_r, p_r, left_speed, right_speed);
      // hllc_flux's four cases: F_L if 0 <= S_L, F*L if 0 <= S*, F*R if 0 < S_R, else F_R.
      // Side K is the one whose (star) flux is taken; `upwind` means F_K itself.
      // (std::isless: the quiet form of <, which GCC may evaluate under a condition.)
      const bool left_supersonic = 0.0 <= left_speed;
      const bool right_supersonic = !std::isless(0.0, right_speed);
      const bool from_left = left_supersonic | (0.0 <= contact_speed);
      const bool upwind = (from_left & left_supersonic) | (!from_left & right_supersonic);
      const double rho = from_left ? rho_l : rho_r;
      const double u = from_left ? u_l : u_r;
      const double ut = from_left ? ut_l : ut_r;
      const double p = from_left ? p_l : p_r;
      const double outer_speed = from_left ? left_speed : right_speed;
      const double total_energy = side_total_energy(rho, u, ut, p, gamma);
      // Physical flux F_K, then F*K = F_K + S_K (U*K - U_K) (eqs. 10.38-10.39, as star_flux).
      const double mass = rho * u;
      const double normal_momentum = mass * u + p;
      const double tangential_momentum = mass * ut;
      const double energy = u * (total_energy + p);
      const double jump_factor = (contact_speed - u) / (outer_speed - contact_speed);
      const double density_jump = jump_factor * rho;
      const double energy_jump =
          jump_factor * (total_energy + p + rho * (outer_speed - u) * contact_speed);
      out.mass[i] = upwind ? mass : mass + outer_speed * density_jump;
      out.normal_momentum[i] =
          upwind ? normal_momentum : normal_momentum + outer_speed * density_jump * outer_speed;
      out.tangential_momentum[i] =
          upwind ? tangential_momentum : tangential_momentum + outer_speed * density_jump * ut;
      out.energy[i] = upwind ? energy : energy + outer_speed * energy_jump;
    }
    if (any_deferred == 0) continue;
    for (int i = chunk; i < chunk_end; ++i) {
      if (deferred[i - chunk]) out.set(i, hllc_flux(left.at(i), right.at(i), gamma));
    }
  }
}

void exact_flux_row(const FaceStateRow& left, const FaceStateRow& right, int begin, int end,
                    double gamma, const FaceFluxRow& out) {
  for (int i = begin; i < end; ++i) out.set(i, exact_flux(left.at(i), right.at(i), gamma));
}

FluxRowFunction flux_row_function(RiemannSolverKind kind) {
  return kind == RiemannSolverKind::exact ? &exact_flux_row : &hllc_flux_row;
}

}  // namespace blast
