// The method a scene asks for, built behind the Simulation interface (for `blast run` and
// `blast study`).
#pragma once

#include <memory>

#include "run/simulation.hpp"
#include "scene/scene.hpp"

namespace blast::tools {

/// Throws what the method's set-up throws (e.g. std::invalid_argument for a scene it cannot run).
[[nodiscard]] std::unique_ptr<Simulation> make_simulation(const Scene& scene);

}  // namespace blast::tools
