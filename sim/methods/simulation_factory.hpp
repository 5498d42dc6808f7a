// The method a scene asks for ([scene] method: fvm, sph, hybrid), built behind the Simulation
// interface: for `blast run`, `blast study`, `blast compare` and the tests that run any method.
#pragma once

#include <memory>

#include "run/simulation.hpp"
#include "scene/scene.hpp"

namespace blast {

/// Throws what the method's set-up throws (e.g. std::invalid_argument for a scene it cannot run).
[[nodiscard]] std::unique_ptr<Simulation> make_simulation(const Scene& scene);

}  // namespace blast
