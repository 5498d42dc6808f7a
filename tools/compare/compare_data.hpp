// What a comparison's report is made of, read back from the run directories alone (so that
// `--reuse` rebuilds it without simulating): each method's curves from its probes.csv (wall
// time, peak density, shock radius against simulated time) and its density lineout along +x from
// the charge at every report time from its saved states; the reference's curves and profiles.
#pragma once

#include <string>
#include <vector>

#include "compare/compare_analysis.hpp"
#include "compare/compare_runner.hpp"

namespace blast::tools {

/// One curve of a lineout plot: radius along +x from the charge, density.
struct LineoutCurve {
  std::string series;  ///< "fvm", "sph", "hybrid", "hybrid-particles", "reference", "sedov-taylor"
  bool particles = false;  ///< dots (particles near the line), else a line / cell steps
  bool cells = false;      ///< grid cells: piecewise constant
  std::vector<double> radius, density;
};

struct LineoutAt {
  double time = 0.0;
  double length = 0.0;  ///< m along +x
  std::vector<LineoutCurve> curves;
  std::vector<std::string> missing;  ///< methods without a state at this time
};

struct MethodData {
  const MethodRun* run = nullptr;
  TimeSeries wall, peak_density, shock_radius;  ///< from probes.csv
  long steps = 0;
};

/// The probes' shock radius is 0 when no ring is denser than the ambient gas by 1 %: after
/// t = 0 that means the shock has left the method's domain (the hybrid's 100 m box), and its
/// radius and peak density have nothing to be compared with.
[[nodiscard]] inline bool shock_left_domain(double time, double shock_radius) {
  return time > 0.0 && shock_radius == 0.0;
}

struct CompareData {
  std::vector<MethodData> methods;  ///< the methods that completed
  std::vector<LineoutAt> lineouts;  ///< one per Compare::times
  TimeSeries reference_peak, reference_shock, sedov_shock;
};

/// Reads probes.csv and the states of every method that completed, samples the lineouts.
/// Throws std::runtime_error naming the file that cannot be read.
[[nodiscard]] CompareData load_compare_data(const Compare& compare, const CompareRuns& runs);

/// The particle spacing of a scene: [sph] particle_spacing for SPH, cell_size / beta for the
/// hybrid, the cell size otherwise.
[[nodiscard]] double particle_spacing_of(const Scene& scene);

}  // namespace blast::tools
