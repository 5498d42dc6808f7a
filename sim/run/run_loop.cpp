// See run_loop.hpp.
#include "run/run_loop.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <sstream>

#include "run/phase_timers.hpp"

namespace blast {

TimeControl make_time_control(const Scene& scene) {
  return TimeControl(scene.time, scene.fvm.first_step_factor, scene.fvm.max_dt_growth,
                     OutputSchedule(scene.output, scene.time.end_time), scene.timestep);
}

namespace {
// The one piece of global state: a signal handler can do nothing but set a flag.
std::atomic<bool> stop_requested{false};
}  // namespace

void request_stop() noexcept {
  stop_requested.store(true);
}
void clear_stop_request() noexcept {
  stop_requested.store(false);
}

RunSummary run_simulation(const Scene& scene, Simulation& simulation,
                          const std::vector<std::unique_ptr<Observer>>& observers,
                          const RunStart& start) {
  using clock = std::chrono::steady_clock;
  const auto wall_start = clock::now();
  auto wall = [&] { return std::chrono::duration<double>(clock::now() - wall_start).count(); };

  TimeControl time_control = make_time_control(scene);
  time_control.resume(start.growth_reference_dt);
  double time = start.time;
  long step = start.step;
  StepChoice last{};
  auto view = [&] {
    return RunView{scene,   simulation, time,   step,
                   last.dt, last.limit, wall(), time_control.growth_reference_dt()};
  };

  RunSummary summary;
  PhaseTimers timers;
  // Calls `event` on every observer, charging each observer's time to its name.
  auto notify = [&](auto&& event) {
    for (const auto& o : observers) timers.time(o->name(), [&] { event(*o); });
  };
  notify([&](Observer& o) { o.on_start(view()); });
  const bool resumed = start.step > 0;
  if (!resumed) notify([&](Observer& o) { o.on_output(view()); });

  const double end = scene.time.end_time;
  while (time < end && step < scene.time.max_steps) {
    if (stop_requested.load()) {
      summary.outcome.interrupted = true;
      notify([&](Observer& o) { o.on_output(view()); });
      break;
    }
    const double stable =
        timers.time("time-step estimate", [&] { return simulation.stable_time_step(); });
    if (!(stable > 0.0) || !std::isfinite(stable)) {
      std::ostringstream why;
      why << "the stable time step is " << stable << " at step " << step << ", time " << time;
      summary.outcome.failure = why.str();
      break;
    }
    const StepChoice choice = time_control.next(time, step, stable);
    timers.time(simulation.step_phase_name(), [&] { simulation.advance(choice.dt); });
    time_control.taken(choice);
    last = choice;
    ++step;
    time = choice.lands_on_output ? time_control.schedule().next_after(time) : time + choice.dt;
    if (auto problem = timers.time("health check", [&] { return simulation.health_problem(); })) {
      std::ostringstream why;
      why.precision(9);
      why << "non-physical state after step " << step << " (time " << time << ", dt " << choice.dt
          << "): " << *problem;
      summary.outcome.failure = why.str();
      break;
    }
    notify([&](Observer& o) { o.on_step(view()); });
    if (choice.lands_on_output) notify([&](Observer& o) { o.on_output(view()); });
  }
  summary.outcome.completed = summary.outcome.failure.empty() && time >= end;
  summary.time = time;
  summary.steps = step;
  summary.wall_seconds = wall();
  summary.outcome.phase_seconds = timers.entries();
  for (const auto& o : observers) o->on_finish(view(), summary.outcome);
  return summary;
}

}  // namespace blast
