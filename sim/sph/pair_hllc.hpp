// Step 4 of the GSPH pair loop (gsph_forces.cpp) with HLLC: the star states (p*, S*) of a batch
// of pair Riemann problems as riemann/hllc.cpp's hllc_star_state gives them, bit for bit. The
// problems that take PVRS or TSRS estimates with an ordered fan (riemann/hllc_lanes.hpp; nearly
// all) are solved in SIMD loops over chunks of pairs, the rest (TRRS, inverted fans) by
// hllc_star_state itself. Before, every pair called hllc_star_state, and bench_sph's HLLC step
// was slower than the exact solver's batched one (2.0e5 against 3.1e5 particle-updates/s).
#pragma once

#include "sph/pair_riemann.hpp"

namespace blast::sph {

/// star_p[k], star_u[k] = hllc_star_state(left_k, right_k, gamma) for k < lanes, the problems
/// read from `batch` (left: rho_l, u_l, p_l; right: rho_r, u_r, p_r; positive densities and
/// pressures).
void hllc_star_states(const PairRiemannBatch::Problems& batch, long lanes, double gamma,
                      double* star_p, double* star_u);

}  // namespace blast::sph
