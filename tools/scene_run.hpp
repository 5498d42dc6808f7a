// One scene run into its run directory with the observers `blast run` assembles (probes,
// progress, states, frames and lineouts, the log), shared by `blast run` and `blast compare`.
#pragma once

#include <optional>

#include "io/run_directory.hpp"
#include "resume.hpp"
#include "run/run_loop.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

namespace blast::tools {

/// Runs `simulation` (built from `scene`, restored to `resume` if given) to the end time,
/// writing what the scene asks for into `dir`; `progress`: the progress / ETA line on stderr
/// (if the scene's [output] progress allows it). A failure is also written to failure.txt.
/// Signals are the caller's business (request_stop()).
RunSummary run_scene_in(const Scene& scene, const RunDirectory& dir, Simulation& simulation,
                        const std::optional<ResumePoint>& resume, bool progress);

}  // namespace blast::tools
