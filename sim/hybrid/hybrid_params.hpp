// The [hybrid] scene section, owned by the coupling: the parameters of the hybrid FVM-SPH
// method (Myers et al. 2024, sec. 4), its parameter list (keys, defaults, docs), reader and
// writer. Registered in scene_sections() by the scene module.
//
// Included by scene/scene.hpp (Scene::hybrid): must not include scene.hpp.
#pragma once

#include <array>
#include <string_view>

#include "scene/param_spec.hpp"

namespace blast {

/// How active particles give their values back to the cells (step 7).
enum class HybridDeposit {
  /// The paper's Eq. 24: the tent-weighted mean of the particles' primitive values.
  primitive_average,
  /// Mass, momentum and total energy deposited with the same weights, then matched to the
  /// FVM's budget of the active region so that the coupling conserves to round-off.
  conservative,
};

enum class HybridThresholdMode { normalised, absolute };

/// How a particle's share of each cell is weighed in step 7 (grid_transfer.hpp).
enum class HybridDepositWeights {
  /// Bilinear (cloud-in-cell) weights of a cell's width: a particle reaches the four nearest
  /// cell centres.
  tent,
  /// The particle's own Gaussian kernel of smoothing length h (at most boundary_width cells / 3,
  /// so that the active cells next to the boundary ring are covered), integrated over each cell.
  kernel,
};

struct HybridParams {
  int beta = 4;  ///< FVM cell size / particle spacing
  HybridThresholdMode threshold_mode = HybridThresholdMode::normalised;
  /// Thresholds on density, velocity (both components) and pressure gradients; <= 0 is off.
  double density_threshold = 0.05;
  double velocity_threshold = 0.05;
  double pressure_threshold = 0.05;
  /// false: flag only cells where the flow is not expanding (div v <= 0), i.e. shocks and the
  /// charge at rest, not the rarefied interior of a blast (flagging.hpp).
  bool flag_expanding = true;
  int active_width = 2;    ///< cells of active SPH around the flagged ones
  int boundary_width = 2;  ///< cells of frozen boundary particles around the active ones
  int gap_fill = 4;        ///< gaps of up to 2 gap_fill cells between active cells are closed
  HybridDeposit deposit = HybridDeposit::conservative;
  HybridDepositWeights deposit_weights = HybridDepositWeights::tent;
  /// 0: off. Else a cell about to leave the SPH region in a gap of the active set stays an SPH
  /// boundary cell (its particles kept, frozen) while the regions computed with the thresholds
  /// scaled by this fraction still hold it: a hysteresis against the flicker of cells whose
  /// flags sit at the thresholds, each of which was laid anew on the lattice when it came back
  /// (HybridSimulation::hold_leaving_cells).
  double hold_fraction = 0.5;
  friend bool operator==(const HybridParams&, const HybridParams&) = default;
};

class SectionReader;
class SectionWriter;

const SectionSpec& hybrid_section();
HybridParams read_hybrid_params(SectionReader& in);
void write_hybrid_params(const HybridParams& params, SectionWriter& out);
std::string_view hybrid_deposit_name(HybridDeposit deposit);

}  // namespace blast
