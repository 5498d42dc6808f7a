// Splitting heavy lattice squares into equal lighter particles.
//
// A lattice of spacing dx gives every particle m = rho dx^2, so the charge of a blast (rho =
// 1000 kg/m^3 in air of 1.225) makes particles ~800 times heavier than the air's. SPH copes
// badly with such neighbours: a heavy particle keeps its mass as its gas expands, and to hold
// air-like densities it would need a support ~28 times wider than its neighbours'; instead it
// ploughs through the light particles as a dense blob. In the 1 kt blast on a 20 cm lattice the
// charge's part-filled edge squares (at (1.5, 0.5) dx from the centre) flew out along
// atan(1/3) = 18.4 degrees and its mirror images: eight hot spots and an octagonal shock.
//
// SPH is at its best with particles of (nearly) equal mass: PySPH's shock tubes, the reference
// runs of our GSPH, lay equal-mass particles at a finer spacing on the dense side
// (shared/reference/gsph-scheme-notes.md). Here a square whose mass exceeds
// max_ratio times the reference mass (the lightest initial state's m = rho_min dx^2) is laid
// as n x n particles on a sub-lattice of spacing dx / n, n = ceil(sqrt(m / (max_ratio m_ref))),
// each with the square's state (density, velocity, specific energy) and mass m / n^2: the
// square's mass, momentum and energy are kept exactly, and no two initial particles differ in
// mass by much more than max_ratio.
#pragma once

#include <cstdint>

#include "eos/ideal_gas.hpp"
#include "scene/scene.hpp"
#include "sph/particles.hpp"

namespace blast::sph {

struct MassSplitting {
  double reference_mass = 0.0;  ///< m_ref: the lightest initial state's lattice mass
  double max_ratio = 0.0;       ///< split squares heavier than max_ratio m_ref; 0 = never

  /// The sub-particles per axis for a square of mass `mass`: 1 (no split) or more; throws
  /// std::invalid_argument beyond 256 (a scene error, reported before the run starts).
  [[nodiscard]] int factor(double mass) const;
};

/// The splitting a scene asks for ([sph] split_mass_ratio) on a lattice of spacing `spacing`:
/// m_ref from the smallest density of the ambient gas and the regions.
[[nodiscard]] MassSplitting mass_splitting(const Scene& scene, double spacing);

/// One lattice square: its centre, side, gas and what its particles are.
struct LatticeSquare {
  double x = 0.0, y = 0.0;  ///< centre
  double spacing = 0.0;     ///< side
  Primitive gas;
  std::int8_t region = 0;      ///< ParticleRegion of its particles
  double kernel_factor = 1.5;  ///< h = kernel_factor x the particles' spacing
};

/// Appends the particles of `square`: one of mass rho dx^2 at its centre, or the n x n of its
/// split (row by row from the lowest), ids next_id, next_id + 1, ... Returns how many.
int append_lattice_square(ParticleArrays& particles, const LatticeSquare& square,
                          const IdealGas& gas, const MassSplitting& splitting,
                          std::int64_t& next_id);

}  // namespace blast::sph
