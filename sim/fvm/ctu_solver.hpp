// The second-order unsplit finite-volume solver for the 2D Euler equations: piecewise-linear
// reconstruction with corner transport upwind (CTU) tracing, after Colella (1990) and as Pyro2's
// `compressible` solver implements it (../shared/reference/fvm-scheme-notes.md, "One step").
// Paper section 3.1 (Myers et al. 2024) uses this scheme for the FVM half of the hybrid.
#pragma once

#include <cstdint>
#include <vector>

#include "eos/ideal_gas.hpp"
#include "fvm/boundary.hpp"
#include "fvm/grid.hpp"
#include "riemann/riemann_types.hpp"
#include "scene/scene.hpp"

namespace blast {

namespace ctu {
struct TileRows;
}

/// Counters of the positivity fallbacks the scheme took (reported in the run log).
struct FvmFallbackCounts {
  std::int64_t traced_face_states = 0;      ///< traced state non-positive: used the cell value
  std::int64_t transverse_corrections = 0;  ///< corrected state non-positive: dropped correction
  /// Steps whose update left a cell non-physical, redone as two first-order half steps.
  std::int64_t first_order_steps = 0;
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

  /// Refills the ghost cells and recomputes primitives and sound speeds everywhere (for
  /// cfl_time_step() and the callers that read primitives(); advance() needs none of it).
  void update_primitives();

  /// The CFL-limited time step, cfl * min over interior cells of min(dx/(|u|+c), dy/(|v|+c)),
  /// from the current primitives (call update_primitives() first).
  [[nodiscard]] double cfl_time_step() const;

  /// Advances the conserved state by dt (steps 1-10 of the notes), from the conserved state
  /// alone. Does not touch primitives(): they still describe the state they were made from.
  /// A step that leaves an interior cell with a non-positive or non-finite density or pressure
  /// is redone from its start as two first-order half steps (see advance_first_order); if even
  /// they fail, the bad state is left for the run's health check to report.
  void advance(double dt);

  /// Bytes the solver allocates for a grid (fields and scratch), for `blast run --plan`.
  [[nodiscard]] static std::size_t memory_bytes(const GridGeometry& geometry,
                                                const FvmParams& params);

 private:
  /// A rectangle of interior cells [i_begin, i_end) x [j_begin, j_end), swept as one piece.
  struct Tile {
    int i_begin, i_end, j_begin, j_end;
  };

  /// One step of the second-order scheme, or of the first-order one while first_order_ is set.
  void advance_once(double dt);
  /// The positivity fallback: donor-cell Godunov (no slopes, no transverse corrections), two
  /// half steps. With the Riemann solvers' fluxes this is positive for Courant numbers summed
  /// over both axes up to 1 (a convex combination of 1D Godunov updates; Perthame & Shu 1996
  /// for HLLE-type fluxes), which the half steps give for any CFL <= 1.
  void advance_first_order(double dt);

  /// Steps 4-10 on a tile: updated_ gets the new state of its cells; adds its fallbacks.
  void sweep_tile(const Tile& tile, double dt, ctu::TileRows& rows, std::int64_t& traced_fallbacks,
                  std::int64_t& corrected_fallbacks);

  GridGeometry geometry_;
  BoundarySet boundaries_;
  IdealGas gas_;
  FvmParams params_;

  ConservedFields conserved_;
  PrimitiveFields primitives_;
  FvmFallbackCounts fallbacks_;
  bool first_order_ = false;  ///< sweep_tile: zero slopes, no transverse corrections

  // Scratch, reused every step (see ctu_solver.cpp, "Organisation").
  ConservedFields updated_;  ///< step 10 writes here, then it is swapped with conserved_
  std::vector<std::vector<double>> tile_rows_;  ///< per thread: storage of its ctu::TileRows
};

}  // namespace blast
