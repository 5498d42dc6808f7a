// How big the next step is: the method's stable step, a smaller first step, a cap on growth (or
// the paper's start-up schedule, Eq. 25, timestep/timestep_schedule.hpp), and clipping so that
// steps land exactly on output times and the end time (../shared/reference/fvm-scheme-notes.md,
// step 2).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "timestep/timestep_params.hpp"

namespace blast {

/// Which constraint set the step (reported in the progress line and probes.csv).
enum class StepLimit { stable, first_step, growth, schedule, output_time, end_time, fixed };
[[nodiscard]] std::string to_string(StepLimit limit);

struct StepChoice {
  double dt = 0.0;
  StepLimit limit = StepLimit::stable;
  bool lands_on_output = false;  ///< the step ends exactly on an output (or the end) time
};

/// The sorted output times of a run: every `interval`, the listed times ([output] times, e.g.
/// the paper's lineout times 18, 100, 225, 631 and 1000 us), and the end time. Steps are
/// clipped to land on each of them exactly (TimeControl::next), so an output at a listed time is
/// the state at that time, not at the step after it.
class OutputSchedule {
 public:
  OutputSchedule(const OutputControls& output, double end_time);
  /// The first output time strictly after `time` (the end time when none is left).
  [[nodiscard]] double next_after(double time) const;
  [[nodiscard]] const std::vector<double>& times() const { return times_; }
  /// Whether `time` is one of the listed times or the end time (not only a multiple of the
  /// interval): observers that thin the regular outputs (states every_outputs) still write these.
  [[nodiscard]] bool listed(double time) const;

 private:
  std::vector<double> times_;
  std::vector<double> listed_;  ///< sorted, each equal to its entry in times_
};

class TimeControl {
 public:
  /// With `timestep` = the paper's schedule, steps that start before its schedule_end are
  /// min(stable, dt_initial n^2) instead of the first-step factor and growth cap; after it the
  /// growth cap applies again (from the last scheduled step), so the step cannot jump.
  TimeControl(const TimeControls& time, double first_step_factor, double max_growth,
              OutputSchedule schedule, TimestepParams timestep = {});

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
  TimestepParams timestep_;
  double first_step_factor_;
  double max_growth_;
  OutputSchedule schedule_;
  std::optional<double> last_dt_;
};

}  // namespace blast
