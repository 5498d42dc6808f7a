// The stand-alone SPH's open sides ([sph] outflow = "zero-gradient", the default): a buffer of
// frozen particles beyond each outflow side that carries the state of the gas just inside, as
// the FVM's zero-gradient ghost cells do (fvm/boundary.cpp). The paper's frozen particles hold
// the initial state throughout; beyond an open side they are a wall of still gas that a leaving
// shock hits (Sod's post-shock state came back 27-33 % off: the stability test "SPH: a shock
// leaves through an outflow end").
//
// The buffer (an outlet buffer zone, as in SPH open-boundary methods, e.g. Lastiwka, Basa &
// Quinlan 2009):
//   - an active particle that crosses an outflow side is not removed: it joins the buffer
//     (frozen), so the buffer has the interior's spacing, mass and h, which the pilot h and the
//     summation density of the particles next to the side count;
//   - every step, the buffer particles take the mean density, velocity and pressure of the
//     active particles within one smoothing length inside the side, in bins two smoothing
//     lengths wide along the side (their volume m / rho stays: the mass follows the density);
//   - a buffer particle moving out through its side drifts with its velocity, and is removed
//     once it lies farther beyond the side than the pilot sums reach (2 x support x h). The
//     lattice's frozen rows, at rest at first, are the first buffer; they drift out when the
//     gas starts to leave;
//   - a pair of such a moving buffer particle and an active one takes the active particle's
//     own pressure and velocity as its star state (ForceLoop::compute's open sides,
//     gsph_forces.cpp): the buffer continues each particle's state across the side, as
//     zero-gradient ghost cells do, and its bin-averaged state, which lags behind a shock
//     leaving through the side, pulls on no particle (Sod's post-shock state at the outlet:
//     3.8 / 5.3 / 5.1 % off in density, pressure, velocity before, 0.37 / 0.47 / 0.76 % with it).
// Only where the gas leaves faster than Mach 0.05 (averaged over the bin) does the bin's buffer
// take its state. Resting gas leaves the frozen rows as laid (a resting lattice's summation
// density is not exactly its density, 1e-4 off: refreshed with it, the rows would stir the
// ambient gas). Where the gas streams in, the buffer keeps what it holds and does not move:
// fixed particles cannot follow an inflow (it needs particles injected, which this does not
// do), and an inflow's state on them would only thin the support. (Tried and dropped, 18 Dec
// 2026: such an inlet - buffer particles that the gas streams in past move in with it, become
// active once inside, and new ones are laid behind the buffer's columns. In a tube it worked
// (Toro's test 5, which streams in through both ends: L1 from 5.7 to 0.495), but a
// rarefaction drawing gas in from rest never opened it (the gas stays below Mach 0.05 next to
// still rows; opening on the pressure next to them as well cost the outlet above its
// accuracy), and where the gas streams in obliquely through two sides (Noh's implosion) the
// columns of a corner ran into one another and the run stopped non-physical.)
// (Two things tried first and dropped: the initial lattice rows taking the interior's state -
// their number density, which the pilot h counts, differs from the compressed interior's:
// 7-10 % off at the outlet; mirror images of the interior laid every step - a particle
// approaching the side meets its own image ever closer: density +15 % there within a few
// steps of a uniform outflow.)
// The hybrid lays its own ring from the FVM (HybridSimulation::lay_outflow_ring) and uses none
// of this (GsphSolver::set_coupled).
#pragma once

#include <cstddef>

#include "eos/ideal_gas.hpp"
#include "sph/ghosts.hpp"
#include "sph/particles.hpp"

namespace blast::sph {

/// How far (x, y) lies beyond the outflow sides of `box` (the largest distance; 0 inside).
[[nodiscard]] double distance_beyond_outflow(const Box& box, double x, double y);

/// Whether a buffer particle at (x, y) beyond an outflow side moves out through it.
[[nodiscard]] bool moves_out(const Box& box, double x, double y, double vx, double vy);

/// Sets the state of the frozen particles [0, real) beyond `box`'s outflow sides from the
/// active particles next to them (see above); returns how many took a new state.
std::size_t refresh_outflow_buffers(ParticleArrays& particles, std::size_t real, const Box& box,
                                    const IdealGas& gas);

}  // namespace blast::sph
