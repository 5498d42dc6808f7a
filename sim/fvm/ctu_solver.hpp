// The second-order unsplit finite-volume solver for the 2D Euler equations: piecewise-linear
// reconstruction with corner transport upwind (CTU) tracing, after Colella (1990) and as Pyro2's
// `compressible` solver implements it (../shared/reference/fvm-scheme-notes.md, "One step").
// Paper section 3.1 (Myers et al. 2024) uses this scheme for the FVM half of the hybrid.
#pragma once

#include <cstdint>

#include "eos/ideal_gas.hpp"
#include "fvm/boundary.hpp"
#include "fvm/grid.hpp"
#include "riemann/riemann_types.hpp"
#include "scene/scene.hpp"

namespace blast {

/// Counters of the positivity fallbacks the scheme took (reported in the run log).
struct FvmFallbackCounts {
  std::int64_t traced_face_states = 0;     ///< traced state non-positive: used the cell value
  std::int64_t transverse_corrections = 0;  ///< corrected state non-positive: dropped correction
};

/// Primitive face states of one direction, in the face frame (normal, tangential velocity).
struct FaceStates {
  CellField density, normal_velocity, tangential_velocity, pressure;
  void resize(std::size_t n);
};

/// Numerical fluxes through the faces of one direction, in Cartesian components.
struct FaceFluxes {
  CellField mass, momentum_x, momentum_y, energy;
  void resize(std::size_t n);
};

class CtuSolver {
 public:
  CtuSolver(const GridGeometry& geometry, const BoundarySet& boundaries, const IdealGas& gas,
            const FvmParams& params);

  [[nodiscard]] const GridGeometry& geometry() const { return geometry_; }
  [[nodiscard]] const IdealGas& gas() const { return gas_; }
  [[nodiscard]] const FvmParams& params() const { return params_; }
  [[nodiscard]] ConservedFields& conserved() { return conserved_; }
  [[nodiscard]] const ConservedFields& conserved() const { return conserved_; }
  /// Primitives of all cells (ghosts included) as of the last update_primitives().
  [[nodiscard]] const PrimitiveFields& primitives() const { return primitives_; }
  [[nodiscard]] const FvmFallbackCounts& fallbacks() const { return fallbacks_; }

  /// Refills the ghost cells and recomputes primitives and sound speeds everywhere.
  void update_primitives();

  /// The CFL-limited time step, cfl * min over interior cells of min(dx/(|u|+c), dy/(|v|+c)),
  /// from the current primitives (call update_primitives() first).
  [[nodiscard]] double cfl_time_step() const;

  /// Advances the conserved state by dt (steps 1-10 of the notes). Recomputes primitives first.
  void advance(double dt);

  /// Bytes the solver allocates for a grid (fields and scratch), for `blast run --plan`.
  [[nodiscard]] static std::size_t memory_bytes(const GridGeometry& geometry,
                                                const FvmParams& params);

 private:
  struct Axis;  // one direction's view of the grid (offset between neighbours, velocities)

  void compute_flattening();
  void compute_slopes(const Axis& axis, FaceStates& slopes);
  void trace(const Axis& axis, const FaceStates& slopes, double dt, FaceStates& left,
             FaceStates& right);
  void solve_predictor_fluxes(const Axis& axis, const FaceStates& left, const FaceStates& right,
                              FaceFluxes& fluxes);
  void compute_corner_divergence();
  void solve_corrected_fluxes(const Axis& axis, double dt);
  void apply_update(double dt);

  GridGeometry geometry_;
  BoundarySet boundaries_;
  IdealGas gas_;
  FvmParams params_;
  RiemannFlux (*riemann_flux_)(const RiemannState&, const RiemannState&, double);

  ConservedFields conserved_;
  PrimitiveFields primitives_;
  FvmFallbackCounts fallbacks_;

  // Scratch, reused every step. Face (i, j) of x is the face i - 1/2 of row j; face (i, j) of y
  // is the face j - 1/2 of column i.
  CellField flattening_;  ///< xi per cell (1 = no flattening); absent when flattening is off
  CellField flattening_x_, flattening_y_;
  FaceStates slopes_x_, slopes_y_;
  FaceStates left_x_, right_x_, left_y_, right_y_;
  FaceFluxes predictor_x_, predictor_y_;  ///< fluxes from the normal-only face states
  FaceFluxes flux_x_, flux_y_;            ///< final fluxes
  CellField corner_divergence_;           ///< div u at corner (i-1/2, j-1/2), for viscosity
};

}  // namespace blast
