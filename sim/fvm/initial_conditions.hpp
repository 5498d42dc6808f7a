// The scene's initial state on the grid: ambient gas plus regions (half-planes, boxes, circular
// charges). A cell cut by a region's edge gets the area-weighted mix of the states that cover it
// (conserved variables averaged over subsamples x subsamples points), as the paper does for the
// charge (Myers et al. 2024, sec. 5; Pyro2's Sedov set-up sub-samples 4 x 4).
#pragma once

#include "eos/ideal_gas.hpp"
#include "fvm/grid.hpp"
#include "scene/scene.hpp"

namespace blast {

/// The grid of a scene's simulated domain (the quadrant with [domain] symmetry = "quadrant",
/// domain/symmetry.hpp) with the solver's ghost cells.
[[nodiscard]] GridGeometry make_geometry(const Scene& scene);

/// The gas state of a region (its pressure computed from `energy` when given).
[[nodiscard]] Primitive region_state(const Region& region, double gamma);

/// The smallest density, pressure and sound speed among the initial states (the ambient gas
/// and every region's), each taken on its own: the scale of the scene's lightest gas.
struct SmallestInitialState {
  double density = 0.0;
  double pressure = 0.0;
  double sound_speed = 0.0;
};
[[nodiscard]] SmallestInitialState smallest_initial_state(const Scene& scene);

/// Index of the last region containing the point, -1 for the ambient gas.
[[nodiscard]] int containing_region(const Scene& scene, double x, double y);

/// The state at a point: the last region containing it, else the ambient gas.
[[nodiscard]] Primitive state_at(const Scene& scene, double x, double y);

/// Fills the interior cells of `fields` with the scene's initial state (ghosts are left alone).
/// A region given by its `energy` gets the pressure that puts exactly that internal energy into
/// the area it covers on this grid (plus the kinetic energy of its velocity, if any); on a
/// quadrant, into four times the area it covers there (the full domain's).
void set_initial_conditions(const Scene& scene, const GridGeometry& geometry,
                            ConservedFields& fields);

}  // namespace blast
