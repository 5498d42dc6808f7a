// The data of one lineout at one output: the FVM profile (the value of the cell under each
// sample point: piecewise constant, as the scheme stores it), the SPH particles near the
// segment (projected onto it), and the scene's analytic reference: the exact Riemann solution
// along the line, or the Sedov-Taylor shock radius where the line crosses it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "run/simulation.hpp"
#include "scene/scene.hpp"

namespace blast::render {

/// Points of one series: distance along the segment from `start`, position, value.
struct LineoutSeries {
  std::string name;  ///< "fvm", "sph", "exact", ...
  std::vector<double> distance, x, y, value;
  void add(double s, double px, double py, double v) {
    distance.push_back(s);
    x.push_back(px);
    y.push_back(py);
    value.push_back(v);
  }
  [[nodiscard]] bool empty() const { return distance.empty(); }
};

struct LineoutData {
  double length = 0.0;
  LineoutSeries fvm{"fvm", {}, {}, {}, {}};
  LineoutSeries sph{"sph", {}, {}, {}, {}};
  LineoutSeries reference{"exact", {}, {}, {}, {}};
  /// Distances where the segment crosses the Sedov-Taylor shock radius.
  std::vector<double> shock_crossings;
  std::string reference_label;  ///< legend text of the reference; empty if none
};

/// The fraction of the segment outside the domain (0 when inside), for a warning.
[[nodiscard]] double lineout_outside_fraction(const Lineout& lineout, const GridGeometry& grid);

/// `grid` null (SPH alone): no FVM profile; the segment is clipped to the scene's domain.
[[nodiscard]] LineoutData sample_lineout(const Lineout& lineout, const Scene& scene,
                                         const GridView* grid, const IdealGas& gas,
                                         const ParticleView* particles, double time);
[[nodiscard]] inline LineoutData sample_lineout(const Lineout& lineout, const Scene& scene,
                                                const GridView& grid, const IdealGas& gas,
                                                const ParticleView* particles, double time) {
  return sample_lineout(lineout, scene, &grid, gas, particles, time);
}

}  // namespace blast::render
