// The [hybrid] section: the single source of its keys, defaults (equal to HybridParams'
// initialisers) and docs.
#include "hybrid/hybrid_params.hpp"

#include "scene/section_io.hpp"

namespace blast {

const SectionSpec& hybrid_section() {
  static const SectionSpec spec{
      "hybrid",
      "Hybrid FVM-SPH coupling (Myers et al. 2024, sec. 4), used when [scene] method = "
      "\"hybrid\": the FVM runs on [domain] cell_size, particles of spacing cell_size / beta "
      "live only around steep gradients.",
      false,
      {integer_param("beta", "4", "-", "FVM cell size / particle spacing (paper: 4)",
                     in_range({1.0, true}, {64.0, true})),
       string_param(
           "threshold_mode", "\"normalised\"",
           "normalised: |grad q| dx / max(|q|, q_ref) (q_ref: the smallest value among the ambient "
           "gas and the regions; velocities also against the local sound speed); "
           "absolute: |grad q| (the paper's code)",
           {"normalised", "absolute"}),
       real_param("density_threshold", "0.05", "-", "flag where the density gradient exceeds this"),
       real_param("velocity_threshold", "0.05", "-",
                  "flag where a velocity gradient exceeds this (normalised by the sound "
                  "speed)"),
       real_param("pressure_threshold", "0.05", "-",
                  "flag where the pressure gradient exceeds this"),
       boolean_param(
           "flag_expanding", "true",
           "false: flag only where the flow is not expanding (div v <= 0): the shock, not "
           "the smooth rarefied interior behind it, whose steep but expanding gradients "
           "the coarse FVM carries"),
       integer_param("active_width", "2", "cells", "active SPH cells around the flagged cells",
                     at_least(0.0)),
       integer_param("boundary_width", "2", "cells",
                     "frozen boundary-particle cells around the active ones", at_least(1.0)),
       integer_param("gap_fill", "4", "cells",
                     "close gaps of up to 2 gap_fill cells between active cells (a frozen ring "
                     "inside the SPH region disturbs it); 0 as the paper's code",
                     at_least(0.0)),
       string_param("deposit", "\"conservative\"",
                    "particles -> cells: conservative (mass, momentum, energy; matched to the "
                    "FVM budget) or primitive-average (the paper's Eq. 24)",
                    {"conservative", "primitive-average"}),
       string_param("deposit_weights", "\"tent\"",
                    "a particle's share of each cell: tent (bilinear, a cell wide) or kernel "
                    "(its Gaussian of smoothing length h, at most boundary_width cells / 3, "
                    "integrated over the cell: no aliasing where particles are sparse; Toro 1-4 "
                    "better, 5 worse; with boundary_width 1 worse than the tent)",
                    {"tent", "kernel"}),
       real_param("hold_fraction", "0.5", "-",
                  "0: off; else cells leaving the SPH region in a gap of the active set stay "
                  "boundary cells (particles kept, frozen) while the regions of the thresholds x "
                  "hold_fraction hold them: no re-laying where flags flicker at the thresholds "
                  "(a shock out through an open end and LeBlanc better; the 1 kt blast's radius "
                  "0.3 % smaller, so the blast scenes set 0)",
                  in_range({0.0, true}, {1.0, false}))},
      {}};
  return spec;
}

std::string_view hybrid_deposit_name(HybridDeposit deposit) {
  return deposit == HybridDeposit::conservative ? "conservative" : "primitive-average";
}

HybridParams read_hybrid_params(SectionReader& in) {
  HybridParams p;
  p.beta = in.small_integer("beta");
  p.threshold_mode = in.string("threshold_mode") == "absolute" ? HybridThresholdMode::absolute
                                                               : HybridThresholdMode::normalised;
  p.density_threshold = in.real("density_threshold");
  p.velocity_threshold = in.real("velocity_threshold");
  p.pressure_threshold = in.real("pressure_threshold");
  p.flag_expanding = in.boolean("flag_expanding");
  p.active_width = in.small_integer("active_width");
  p.boundary_width = in.small_integer("boundary_width");
  p.gap_fill = in.small_integer("gap_fill");
  p.deposit = in.string("deposit") == "primitive-average" ? HybridDeposit::primitive_average
                                                          : HybridDeposit::conservative;
  p.deposit_weights = in.string("deposit_weights") == "kernel" ? HybridDepositWeights::kernel
                                                               : HybridDepositWeights::tent;
  p.hold_fraction = in.real("hold_fraction");
  return p;
}

void write_hybrid_params(const HybridParams& p, SectionWriter& out) {
  out.integer("beta", p.beta);
  out.string("threshold_mode",
             p.threshold_mode == HybridThresholdMode::absolute ? "absolute" : "normalised");
  out.real("density_threshold", p.density_threshold);
  out.real("velocity_threshold", p.velocity_threshold);
  out.real("pressure_threshold", p.pressure_threshold);
  out.boolean("flag_expanding", p.flag_expanding);
  out.integer("active_width", p.active_width);
  out.integer("boundary_width", p.boundary_width);
  out.integer("gap_fill", p.gap_fill);
  out.string("deposit", hybrid_deposit_name(p.deposit));
  out.string("deposit_weights",
             p.deposit_weights == HybridDepositWeights::kernel ? "kernel" : "tent");
  out.real("hold_fraction", p.hold_fraction);
}

}  // namespace blast
