// The [domain_growth] scene section, owned by the domain room: the growing-domain protocol of
// the stand-alone FVM and SPH baselines (Myers et al. 2024, sec. 5.1): start with a small square
// around the blast and enlarge it when the shock nears an edge, up to the scene's [domain].
// Its parameter list (single source of keys, defaults and docs), reader and writer.
//
// Included by scene/scene.hpp (Scene::growth), so it must not include scene.hpp.
#pragma once

#include <vector>

#include "scene/param_spec.hpp"

namespace blast {

struct DomainGrowthParams {
  bool enabled = false;
  double initial_size = 10.0;  ///< side of the first square, centred on the blast [m]
  /// The side grows by increments[k] while it is below limits[k], by the last increment after
  /// the last limit: 10 m -> +5 m to 50 m -> +10 m to 100 m -> +25 m (paper sec. 5.1).
  std::vector<double> increments{5.0, 10.0, 25.0};
  std::vector<double> limits{50.0, 100.0};
  /// A cell is disturbed where its density or total energy departs from the ambient gas's by
  /// more than this relative amount.
  double threshold = 1e-6;
  int margin_cells = 10;  ///< grow when a disturbed cell is this close to an edge (cells)
  friend bool operator==(const DomainGrowthParams&, const DomainGrowthParams&) = default;
};

class SectionReader;
class SectionWriter;

/// The [domain_growth] keys: enabled, initial_size, increments, limits, threshold, margin_cells.
const SectionSpec& domain_growth_section();

/// Reads and validates [domain_growth] (the checks against [domain] and the method are the
/// parser's); problems go to the reader's log.
DomainGrowthParams read_domain_growth_params(SectionReader& in);

/// Writes every [domain_growth] key with its value.
void write_domain_growth_params(const DomainGrowthParams& params, SectionWriter& out);

}  // namespace blast
