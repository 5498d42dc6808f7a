// The gradients that the GSPH pair reconstruction needs, and the velocity divergence of the
// conduction switch (paper Eq. 21), for every real particle (frozen boundary particles too: the
// active particles next to them reconstruct from their slopes):
//   grad q_i = sum_j (m_j / rho_j) (q_j - q_i) grad_i W(r_ij, h_i)   for q = rho, p, vx, vy,
//   div v_i  = -(1 / rho_i) sum_j m_j (v_i - v_j) . grad_i W(r_ij, h_i).
// The density gradient uses the same difference form (PySPH uses sum_j m_j grad W, the
// derivative of the summation density): it is exactly zero in uniform gas even where the
// neighbourhood is cut, e.g. at the outer edge of a frozen layer.
#pragma once

#include "sph/neighbour_list.hpp"
#include "sph/particles.hpp"

namespace blast::sph {

template <class Kernel>
void compute_gradients(ParticleArrays& particles, const NeighbourList& neighbours);

}  // namespace blast::sph
