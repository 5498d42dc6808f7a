// Step 2 of the hybrid coupling (Myers et al. 2024, sec. 4 and Fig. 3B): flag the FVM cells
// whose gradient of density, x- or y-velocity or pressure exceeds a threshold.
//
// Gradients are central differences of the primitive variables over the two neighbours (ghost
// cells filled). Two kinds of threshold:
//  - absolute: |grad q| > threshold_q, as the paper's code (24 for its dimensionless blast);
//  - normalised: |grad q| dx / max(|q|, q_ref) > threshold_q, dimensionless, so that one
//    threshold carries from one scene or unit system to another: the cell-to-cell jump relative
//    to the local value, or to q_ref (the initial states' smallest value) where the local value is smaller (the
//    near-vacuum inside a blast, whose density falls smoothly by orders of magnitude, is not a
//    wave SPH must resolve); velocities relative to max(|v|, local sound speed, q_ref) — a
//    Mach-number jump, finite where v crosses zero.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "fvm/grid.hpp"

namespace blast::hybrid {

enum class ThresholdMode { absolute, normalised };

/// Thresholds and references in the order density, velocity_x, velocity_y, pressure. A
/// threshold <= 0 switches that variable's criterion off.
struct FlagCriteria {
  ThresholdMode mode = ThresholdMode::normalised;
  std::array<double, 4> threshold{0.5, 0.5, 0.5, 0.5};
  std::array<double, 4> reference{1.0, 1.0, 1.0, 1.0};  ///< q_ref, normalised mode only
  double gamma = 1.4;  ///< for the local sound speed of the normalised velocity criterion
  /// false: only cells with div v <= 0 (central differences) can be flagged. A shock compresses
  /// (div v < 0) and a charge at rest has div v = 0; the rarefied interior of a blast expands
  /// (div v > 0) and, though its gradients are steep on the coarse grid, is smooth — with it
  /// flagged, the SPH region fills the whole blast instead of a band around the shock.
  bool flag_expanding = true;
};

/// 1 for every flagged interior cell, row-major [ny][nx]. Needs primitives with ghost cells.
[[nodiscard]] std::vector<std::uint8_t> flag_cells(const GridGeometry& geometry,
                                                   const PrimitiveFields& primitives,
                                                   const FlagCriteria& criteria);

}  // namespace blast::hybrid
