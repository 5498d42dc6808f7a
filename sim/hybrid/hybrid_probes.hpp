// Diagnostics of the hybrid solution as a whole: where a cell is SPH-active its particles are
// the solution, elsewhere the FVM cell is. These are the hybrid counterparts of the grid's
// run/probes and the particles' sph/particle_probes.
#pragma once

#include <functional>

#include "run/probes.hpp"
#include "run/simulation.hpp"

namespace blast::hybrid {

/// Volume-weighted mean |rho - rho_exact(x, y)| over x in [x_low, x_high]:
///  - in SPH-active cells, over their active particles with volume m / rho (as
///    sph::density_l1_error);
///  - in the other cells, the cell value against the exact density at the cell's beta x beta
///    lattice sites, each with volume (dx / beta)^2 — the midpoint rule on the particle
///    lattice, so that both parts are sampled alike.
/// Needs a hybrid state: a grid with regions, and particles (possibly none).
[[nodiscard]] double density_l1_error(const GridView& grid, const ParticleView& particles,
                                      int beta,
                                      const std::function<double(double, double)>& exact_density,
                                      double x_low, double x_high);

/// The hybrid's radial density profile, from what carries the gas where: the active particles
/// of SPH-active cells and, elsewhere, each cell's value at its beta x beta lattice sites (as
/// density_l1_error samples it), in rings of `bin_width` (the particle spacing) around `center`.
/// The coarse cells alone put a shock the particles resolve a cell behind it, smeared.
[[nodiscard]] RadialProfile radial_density_profile(const GridView& grid,
                                                   const ParticleView& particles, int beta,
                                                   std::array<double, 2> center, double bin_width);

/// Particles per SPH-active or boundary cell is beta^2 on a full lattice; this counts the
/// interior cells in each region, [fvm_only, sph_boundary, sph_active].
struct RegionCounts {
  long fvm_only = 0, sph_boundary = 0, sph_active = 0;
};
[[nodiscard]] RegionCounts count_regions(const GridView& grid);

}  // namespace blast::hybrid
