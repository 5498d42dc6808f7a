// The particle side of the growing domain (paper sec. 5.1, domain/domain_growth.hpp): when the
// box grows, the frozen boundary rows of the sides that moved become ordinary particles (they
// hold the ambient gas they were laid with) and the lattice is extended with ambient particles,
// new frozen rows outside the new box. Particles already there keep their state and ids.
#pragma once

#include <array>
#include <cstdint>

#include "scene/scene.hpp"
#include "sph/particles.hpp"

namespace blast::sph {

/// Extends the real particles `particles` (ghosts dropped) from `old_box` to `new_box`, which
/// holds it: frozen particles inside new_box become active; lattice sites of new_box and its
/// frozen rows that lay outside old_box and its frozen rows get new particles, with ids above
/// every id the particles hold (taken from the particles, not from a counter: after a restart
/// the saved particles include the rows of earlier growths).
void grow_lattice(ParticleArrays& particles, const Scene& scene, const Domain& old_box,
                  const Domain& new_box);

/// Whether an active particle within `margin` of a side marked in `sides` (Side order) of `box`
/// moves faster than `speed`: the blast has reached it. (Speed, not density: the summation
/// density of the ambient lattice is not exactly the ambient density, its velocity is 0.)
[[nodiscard]] bool particle_disturbance_near_edge(const ParticleArrays& particles,
                                                  std::size_t real, const Domain& box,
                                                  double margin, double speed,
                                                  const std::array<bool, 4>& sides);

}  // namespace blast::sph
