// The [domain_growth] section: the single source of its keys, defaults (equal to
// DomainGrowthParams' initialisers) and docs.
#include "domain/growth_params.hpp"

#include <string>

#include "scene/section_io.hpp"

namespace blast {

const SectionSpec& domain_growth_section() {
  static const SectionSpec spec{
      "domain_growth",
      "The growing domain of the stand-alone FVM and SPH baselines (Myers et al. 2024, sec. 5.1): "
      "start with a square around the blast ([probes] center) and enlarge it, keeping every cell, "
      "when the shock nears an edge, up to [domain]. Method fvm or sph.",
      false,
      {boolean_param("enabled", "false", "start small and grow, instead of simulating [domain]"),
       real_param("initial_size", "10.0", "length [m]",
                  "side of the first square, centred on the blast (rounded out to whole cells)",
                  greater_than(0.0)),
       real_list_param("increments", "[5.0, 10.0, 25.0]", "length [m]",
                       "the side grows by increments[k] while it is below limits[k], then by the "
                       "last increment",
                       greater_than(0.0, "one more than limits")),
       real_list_param("limits", "[50.0, 100.0]", "length [m]",
                       "side lengths where the next increment takes over",
                       greater_than(0.0, "increasing")),
       real_param("threshold", "1e-06", "-",
                  "FVM: a cell is disturbed where its density or energy departs from the ambient "
                  "gas's by more than this relative amount; SPH: a particle where its speed "
                  "exceeds this fraction of the ambient sound speed",
                  at_least(0.0)),
       integer_param("margin_cells", "10", "cells",
                     "grow when a disturbed cell (FVM) or particle (SPH) is this close to an edge",
                     at_least(1.0, ">= [fvm] ghost_cells + 4 keeps the edges exactly ambient"))},
      {}};
  return spec;
}

DomainGrowthParams read_domain_growth_params(SectionReader& in) {
  DomainGrowthParams p;
  p.enabled = in.boolean("enabled");
  p.initial_size = in.real("initial_size");
  p.increments = in.real_list("increments");
  p.limits = in.real_list("limits");
  p.threshold = in.real("threshold");
  p.margin_cells = in.small_integer("margin_cells");
  if (in.valid("increments") && in.valid("limits") && p.increments.size() != p.limits.size() + 1) {
    in.problem("increments", "increments has " + std::to_string(p.increments.size()) +
                                 " values; it needs one more than limits (" +
                                 std::to_string(p.limits.size()) + ")");
  }
  for (std::size_t k = 1; in.valid("limits") && k < p.limits.size(); ++k) {
    if (!(p.limits[k] > p.limits[k - 1])) {
      in.problem("limits", "limits[" + std::to_string(k) + "] = " + format_real(p.limits[k]) +
                               " must be > limits[" + std::to_string(k - 1) + "] = " +
                               format_real(p.limits[k - 1]));
    }
  }
  return p;
}

void write_domain_growth_params(const DomainGrowthParams& p, SectionWriter& out) {
  out.boolean("enabled", p.enabled);
  out.real("initial_size", p.initial_size);
  out.reals("increments", p.increments);
  out.reals("limits", p.limits);
  out.real("threshold", p.threshold);
  out.integer("margin_cells", p.margin_cells);
}

}  // namespace blast
