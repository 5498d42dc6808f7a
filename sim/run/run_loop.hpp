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

/// The time controls of a scene (first-step factor, growth cap, outputs).
[[nodiscard]] TimeControl make_time_control(const Scene& scene);

/// Runs `simulation` from time 0 to the scene's end time (or max_steps). A non-physical state
/// stops the run: the outcome names the cell, the step and the time, and every observer's
/// on_finish is still called so that nothing already written is lost.
RunSummary run_simulation(const Scene& scene, Simulation& simulation,
                          const std::vector<std::unique_ptr<Observer>>& observers);

}  // namespace blast
