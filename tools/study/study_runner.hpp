// Runs the points of a study in this process, one after the other, and records for each its
// cost (wall, CPU, peak memory, steps, cells, particles) and its errors against the answer.
// A point that fails (set-up error, non-physical state, wall limit) is recorded as such and the
// study goes on.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "study/accuracy.hpp"
#include "study/resource_meter.hpp"
#include "study/study.hpp"

namespace blast::tools {

struct PointResult {
  StudyPoint point;
  std::string status = "ok";  ///< "ok", or what went wrong ("failed: ...", "stopped: ...")
  ResourceUse cost;
  long steps = 0;
  long cells = 0;          ///< grid cells (interior)
  long particles_max = 0;  ///< most particles alive at once (all regions)
  double time = 0.0;       ///< time reached
  PointErrors errors;
  [[nodiscard]] bool ok() const { return status == "ok"; }
  /// The cost the study plots (wall or CPU seconds).
  [[nodiscard]] double plotted_cost(const Study& study) const {
    return study.plot_cpu_time ? cost.cpu_seconds : cost.wall_seconds;
  }
  /// The study's error of this point (NaN when not measured).
  [[nodiscard]] double error(StudyError which) const;
};

struct StudyResults {
  std::vector<PointResult> points;
  std::string answer_name;        ///< what the errors are against
  double answer_wall_seconds = 0.0;  ///< cost of computing the answer (radial solver)
  bool interrupted = false;       ///< SIGINT / SIGTERM: the remaining points did not run
};

/// Runs every point, printing a line per point on `progress`.
[[nodiscard]] StudyResults run_study(const Study& study, std::ostream& progress);

}  // namespace blast::tools
