// How big the next step is: the method's stable step, a smaller first step, a cap on growth, and
// clipping so that steps land exactly on output times and the end time
// (../shared/reference/fvm-scheme-notes.md, step 2).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace blast {

/// Which constraint set the step (reported in the progress line and probes.csv).
enum class StepLimit { stable, first_step, growth, output_time, end_time, fixed };
[[nodiscard]] std::string to_string(StepLimit limit);

struct StepChoice {
  double dt = 0.0;
  StepLimit limit = StepLimit::stable;
  bool lands_on_output = false;  ///< the step ends exactly on an output (or the end) time
};

/// The sorted output times of a run: every `interval`, the listed times, and the end time.
class OutputSchedule {
 public:
  OutputSchedule(const OutputControls& output, double end_time);
  /// The first output time strictly after `time` (the end time when none is left).
  [[nodiscard]] double next_after(double time) const;
  [[nodiscard]] const std::vector<double>& times() const { return times_; }

 private:
  std::vector<double> times_;
};

class TimeControl {
 public:
  TimeControl(const TimeControls& time, double first_step_factor, double max_growth,
              OutputSchedule schedule);

  /// The next step from `time`, given the method's stable step now. `step` counts from 0.
  [[nodiscard]] StepChoice next(double time, long step, double stable_dt);
  /// Commits a step: remembers dt for the growth cap.
  void taken(const StepChoice& choice);
  /// The step the next growth cap is based on (absent before the first step). A restart saves it
  /// and gives it back through resume(), so that a resumed run takes the same steps.
  [[nodiscard]] std::optional<double> growth_reference_dt() const { return last_dt_; }
  void resume(std::optional<double> growth_reference_dt) { last_dt_ = growth_reference_dt; }
  [[nodiscard]] const OutputSchedule& schedule() const { return schedule_; }

 private:
  TimeControls time_;
  double first_step_factor_;
  double max_growth_;
  OutputSchedule schedule_;
  std::optional<double> last_dt_;
};

}  // namespace blast
