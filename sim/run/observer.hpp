// Observers of a run: the probe writer, the progress line, and later the renderer and the HDF5
// writer. The run loop calls them; they read the simulation and never change it. Only the
// observers a scene asks for are constructed (see tools/, run assembly).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "run/simulation.hpp"
#include "run/time_control.hpp"
#include "scene/scene.hpp"

namespace blast {

/// Everything an observer may look at, at one moment of the run.
struct RunView {
  const Scene& scene;
  const Simulation& simulation;
  double time = 0.0;
  long step = 0;       ///< steps taken so far
  double dt = 0.0;     ///< the last step (0 before the first)
  StepLimit limit = StepLimit::stable;
  double wall_seconds = 0.0;  ///< since the loop started
  /// What the next step's growth cap is based on (TimeControl::growth_reference_dt); saved in
  /// restart states.
  std::optional<double> growth_reference_dt;
};

/// How the run ended.
struct RunOutcome {
  bool completed = false;    ///< reached the end time
  bool interrupted = false;  ///< stopped early on request (SIGINT / SIGTERM)
  std::string failure;       ///< non-empty when the numerics failed (what, where, step, time)
  /// Wall seconds per phase: the method's step, its time-step estimate, the health check, and
  /// each observer by name.
  std::vector<std::pair<std::string, double>> phase_seconds;
};

class Observer {
 public:
  virtual ~Observer() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  /// Before the first step (time 0 or the restart time).
  virtual void on_start(const RunView&) {}
  /// After every step.
  virtual void on_step(const RunView&) {}
  /// At every output time, at the start, and once more when the run is interrupted (so that
  /// the state at the interruption is written).
  virtual void on_output(const RunView&) {}
  /// Once, at the end, whatever the outcome.
  virtual void on_finish(const RunView&, const RunOutcome&) {}
};

}  // namespace blast
