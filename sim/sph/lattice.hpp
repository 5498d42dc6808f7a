// The initial particles of a scene: a square lattice of spacing dx over the domain (sites at the
// centres of dx x dx squares), each particle carrying the gas of its square, m = rho dx^2,
// h = eta dx. Where a region's edge cuts a square (the charge of a blast), the square gets the
// area-weighted mix of mass, momentum and energy of the states covering it: the same
// sub-sampling as the FVM's cut cells (fvm/initial_conditions, the paper's Table 1 caption), so
// that a charge given by its energy holds exactly that energy on the lattice too. A square much
// heavier than the lightest gas's (the charge) is laid as n x n lighter particles
// (mass_splitting.hpp, [sph] split_mass_ratio).
// Outflow sides get `frozen_layers` rows of frozen boundary particles outside the domain, which
// hold the initial state (the paper's boundary particles); reflecting and periodic sides get
// ghosts instead (ghosts.hpp).
#pragma once

#include "scene/scene.hpp"
#include "sph/particles.hpp"

namespace blast::sph {

/// The lattice spacing: [sph] particle_spacing, else [domain] cell_size.
[[nodiscard]] double particle_spacing(const Scene& scene);

/// Frozen rows needed at an outflow side: the widest kernel of the step (the pilot density's
/// 2 support h, h = eta dx) in whole spacings.
[[nodiscard]] int frozen_layers(const Scene& scene);

/// The particles of the scene, ids 0, 1, ... in lattice order (row by row, from y_min; the
/// particles of a split square consecutively, row by row).
[[nodiscard]] ParticleArrays make_lattice(const Scene& scene);

/// The same on `box`, a part of the simulated domain with the lattice's sites and its own
/// boundary kinds (a window of a growing domain); the scene's regions and energies as on the
/// whole domain, as long as the regions lie inside `box`.
[[nodiscard]] ParticleArrays make_lattice(const Scene& scene, const Domain& box);

}  // namespace blast::sph
