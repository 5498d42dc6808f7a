// See time_control.hpp.
#include "run/time_control.hpp"

#include <algorithm>
#include <cmath>

#include "timestep/timestep_schedule.hpp"

namespace blast {

std::string to_string(StepLimit limit) {
  switch (limit) {
    case StepLimit::stable: return "cfl";
    case StepLimit::first_step: return "first-step";
    case StepLimit::growth: return "growth-cap";
    case StepLimit::schedule: return "eq25-cap";
    case StepLimit::output_time: return "output-time";
    case StepLimit::end_time: return "end-time";
    case StepLimit::fixed: return "fixed";
  }
  return "?";
}

OutputSchedule::OutputSchedule(const OutputControls& output, double end_time) {
  if (output.interval && *output.interval > 0.0) {
    // k * interval, computed by multiplication so that times do not drift.
    const long count = static_cast<long>(std::floor(end_time / *output.interval * (1.0 + 1e-12)));
    for (long k = 1; k <= count; ++k) times_.push_back(static_cast<double>(k) * *output.interval);
  }
  for (double t : output.times) {
    if (t > 0.0 && t <= end_time) times_.push_back(t);
  }
  times_.push_back(end_time);
  std::sort(times_.begin(), times_.end());
  // Merge times closer than a relative 1e-12: they are the same output.
  std::vector<double> merged;
  for (double t : times_) {
    if (merged.empty() || t - merged.back() > 1e-12 * std::max(1e-300, std::abs(t))) {
      merged.push_back(t);
    } else {
      merged.back() = std::max(merged.back(), t);
    }
  }
  times_ = merged;
  if (times_.back() != end_time) times_.back() = end_time;
  // The listed times as they appear in times_ (a listed time merged with a nearby interval
  // time is the merged value), so that listed() can compare exactly with a run's time.
  for (double t : output.times) {
    if (!(t > 0.0 && t <= end_time)) continue;
    auto it = std::lower_bound(times_.begin(), times_.end(), t * (1.0 - 1e-12));
    if (it != times_.end()) listed_.push_back(*it);
  }
  listed_.push_back(end_time);
  std::sort(listed_.begin(), listed_.end());
  listed_.erase(std::unique(listed_.begin(), listed_.end()), listed_.end());
}

bool OutputSchedule::listed(double time) const {
  return std::binary_search(listed_.begin(), listed_.end(), time);
}

double OutputSchedule::next_after(double time) const {
  auto it = std::upper_bound(times_.begin(), times_.end(), time);
  return it == times_.end() ? times_.back() : *it;
}

TimeControl::TimeControl(const TimeControls& time, double first_step_factor, double max_growth,
                         OutputSchedule schedule, TimestepParams timestep)
    : time_(time),
      timestep_(timestep),
      first_step_factor_(first_step_factor),
      max_growth_(max_growth),
      schedule_(std::move(schedule)) {}

StepChoice TimeControl::next(double time, long step, double stable_dt) {
  StepChoice choice{stable_dt, StepLimit::stable, false};
  if (time_.fixed_dt) {
    choice = {*time_.fixed_dt, StepLimit::fixed, false};
  } else if (const auto cap = scheduled_dt_cap(timestep_, time, step)) {
    // Eq. 25: the schedule replaces the first-step factor and the growth cap.
    if (*cap < choice.dt) choice = {*cap, StepLimit::schedule, false};
  } else if (step == 0) {
    choice = {stable_dt * first_step_factor_, StepLimit::first_step, false};
  } else if (last_dt_ && choice.dt > max_growth_ * *last_dt_) {
    choice = {max_growth_ * *last_dt_, StepLimit::growth, false};
  }
  // Clip to the next output: a step that would end within a relative 1e-10 of it is stretched
  // to it, so that no sliver of a step is left over.
  const double target = schedule_.next_after(time);
  const double remaining = target - time;
  if (choice.dt >= remaining * (1.0 - 1e-10)) {
    choice.dt = remaining;
    choice.limit = target == time_.end_time ? StepLimit::end_time : StepLimit::output_time;
    choice.lands_on_output = true;
  }
  return choice;
}

void TimeControl::taken(const StepChoice& choice) {
  // A step shortened to land on an output time says nothing about stability: do not let it
  // throttle the growth of the next step.
  if (choice.limit != StepLimit::output_time && choice.limit != StepLimit::end_time) {
    last_dt_ = choice.dt;
  } else if (!last_dt_) {
    last_dt_ = choice.dt;
  }
}

}  // namespace blast
