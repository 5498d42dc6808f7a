// `blast run --resume RUN_DIR`: continue a run from the newest complete state in
// RUN_DIR/states/. The scene is RUN_DIR/scene.toml (the exact scene that ran); the state gives
// the fields, time, step and the time-step history, so the resumed run takes the same steps as
// an uninterrupted one and ends in a bit-identical state (without --set overrides).
#pragma once

#include <filesystem>
#include <iosfwd>

#include "run/run_loop.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

namespace blast::tools {

/// The run directory without a trailing separator ("runs/sod-x/" -> "runs/sod-x").
[[nodiscard]] std::filesystem::path normal_run_dir(const std::filesystem::path& run_dir);

/// RUN_DIR/scene.toml.
[[nodiscard]] std::filesystem::path resume_scene_path(const std::filesystem::path& run_dir);

/// The folder that holds RUN_DIR (what --output would be), after checking that RUN_DIR is
/// named after the scene (runs/<scene-name>/). Throws std::runtime_error when it is not.
[[nodiscard]] std::string resume_output_root(const std::filesystem::path& run_dir,
                                             const Scene& scene);

struct ResumePoint {
  std::filesystem::path state_path;
  RunStart start;
};

/// Restores `simulation` from the newest complete state of `run_dir` and returns where the run
/// continues. Also: drops the rows of probes.csv after that step (a newer state that did not
/// read back leaves rows the resumed run writes again) and keeps the first run's log as
/// log.before-<step>.txt. Notes (skipped files, a changed scene) go to `notes`. Throws
/// std::runtime_error when there is nothing to resume from or the state does not fit.
[[nodiscard]] ResumePoint resume_run(const std::filesystem::path& run_dir, const Scene& scene,
                                     Simulation& simulation, std::ostream& notes);

}  // namespace blast::tools
