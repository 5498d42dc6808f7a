// See scene_run.hpp.
#include "scene_run.hpp"

#include <iostream>
#include <memory>

#include "io/probe_writer.hpp"
#include "io/run_log.hpp"
#include "io/state_observer.hpp"
#include "render_observer_factory.hpp"
#include "run/progress.hpp"

namespace blast::tools {

RunSummary run_scene_in(const Scene& scene, const RunDirectory& dir, Simulation& simulation,
                        const std::optional<ResumePoint>& resume, bool progress) {
  const bool resuming = resume.has_value();
  std::vector<std::unique_ptr<Observer>> observers;
  if (scene.probes.enabled) {
    observers.push_back(std::make_unique<ProbeWriter>(dir.file("probes.csv"), scene, resuming));
  }
  if (scene.output.progress && progress) {
    observers.push_back(std::make_unique<ProgressObserver>(std::cerr));
  }
  if (scene.states.enabled) {
    observers.push_back(std::make_unique<StateObserver>(
        dir.file("states"), scene,
        resume ? std::optional<long>(resume->start.step) : std::nullopt));
  }
  if (auto render = make_render_observer(scene, dir.path())) {
    observers.push_back(std::move(render));
  }
  std::vector<std::string> names;
  for (const auto& o : observers) names.push_back(o->name());
  observers.insert(observers.begin(), std::make_unique<RunLog>(dir.file("log.txt"), names));
  const RunSummary summary =
      run_simulation(scene, simulation, observers, resume ? resume->start : RunStart{});
  if (!summary.outcome.interrupted && !summary.outcome.failure.empty()) {
    write_file_atomically(dir.file("failure.txt"), summary.outcome.failure + "\n");
  }
  return summary;
}

}  // namespace blast::tools
