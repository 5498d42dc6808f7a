// Smoothing lengths and densities (Myers et al. 2024, Eqs. 13, 19, 20; PySPH's GSPHScheme):
//   1. pilot density with doubled smoothing lengths, rho~_i = m_i n~_i, n~_i = sum_j W(r_ij, 2 h_i)
//      (Eq. 19 with m_j replaced by m_i: the smoother kernel keeps h from following particle
//      noise),
//   2. h_i = eta (m_i / rho~_i)^(1/2) = eta n~_i^(-1/2) (Eq. 20, d = 2),
//   3. summation density rho_i = sum_j m_j W(r_ij, h_i) (Eq. 13), self term included,
//   4. the ideal-gas EOS p = (gamma - 1) rho e, c = sqrt(gamma p / rho).
// Only active particles are updated: frozen boundary particles hold their values.
//
// Why n~ and not Eq. 19's sum_j m_j W (PySPH's): the two agree for equal masses, but on a lattice
// of unequal masses h must measure the particle's own volume, m_i / rho_i, not the mass of its
// neighbours. Next to the 1 kt charge (m 40 kg among air particles of 0.049 kg, 20 cm apart),
// sum_j m_j W at an air particle is the charge's mass: h fell to 0.035 m (support 3h < the
// spacing), the particle's summation density became its self term alone (11 instead of 1.2),
// and the next pilot sum, seeing only itself, returned h = 0.19. h flipped between the two
// every step, whatever dt, and the particle's energy went negative after about 10 steps
// (PySPH 1.0b1 does the same on that lattice). Counting particles gives the lattice's own h,
// 1.5 dx, at a mass contrast as anywhere else.
#pragma once

#include <cstddef>

#include "eos/ideal_gas.hpp"
#include "sph/cell_list.hpp"
#include "sph/neighbour_list.hpp"
#include "sph/particles.hpp"

namespace blast::sph {

/// Steps 1-2 for the active particles among [0, real): the pilot sums scan `cells`, built on
/// every particle (ghosts included).
template <class Kernel>
void update_smoothing_lengths(ParticleArrays& particles, std::size_t real, const CellList& cells,
                              double kernel_factor);

/// Step 3 for the active particles among the list's owners.
template <class Kernel>
void summation_density(ParticleArrays& particles, const NeighbourList& neighbours);

/// Step 4 for the active particles among [0, real).
void apply_equation_of_state(ParticleArrays& particles, std::size_t real, const IdealGas& gas);

}  // namespace blast::sph
