// The run loop: advance to the end time, check the state after every step, and call the
// observers at each step and each output time.
#pragma once

#include <memory>
#include <vector>

#include "run/observer.hpp"
#include "run/simulation.hpp"
#include "run/time_control.hpp"
#include "scene/scene.hpp"

namespace blast {

struct RunSummary {
  RunOutcome outcome;
  double time = 0.0;
  long steps = 0;
  double wall_seconds = 0.0;
};

/// Where a run starts: time 0, or the time, step and growth reference of a restart state.
struct RunStart {
  double time = 0.0;
  long step = 0;
  std::optional<double> growth_reference_dt;
};

/// The time controls of a scene (first-step factor, growth cap, outputs).
[[nodiscard]] TimeControl make_time_control(const Scene& scene);

/// Asks the running loop to stop after the current step (async-signal-safe: it only sets an
/// atomic flag). The loop then calls on_output once more, so the state at the stop is written,
/// and finishes with outcome.interrupted.
void request_stop() noexcept;
/// Clears a stop request (a new run in the same process).
void clear_stop_request() noexcept;

/// Runs `simulation` from `start` to the scene's end time (or max_steps). A non-physical state
/// stops the run: the outcome names the cell, the step and the time, and every observer's
/// on_finish is still called so that nothing already written is lost. A resumed run calls
/// on_start but not the initial on_output (that state was written by the first run).
RunSummary run_simulation(const Scene& scene, Simulation& simulation,
                          const std::vector<std::unique_ptr<Observer>>& observers,
                          const RunStart& start = {});

}  // namespace blast
