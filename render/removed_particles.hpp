// Where particles were removed since the last frame. The simulation reports only the particles
// it has; stable particle ids (DESIGN.md) let the renderer find the ones that disappeared by
// comparing the ids of two outputs, and mark their last known positions.
#pragma once

#include <cstdint>
#include <vector>

#include "render/particle_layer.hpp"
#include "run/simulation.hpp"

namespace blast::render {

class RemovalTracker {
 public:
  /// The particles present at the previous call and absent now (none at the first call).
  /// `particles` null means no particles. O(N) when ids are sorted, O(N log N) otherwise.
  const RemovedParticles& update(const ParticleView* particles);

 private:
  std::vector<std::int64_t> ids_;  // the previous call's particles, sorted by id
  std::vector<double> x_, y_;
  RemovedParticles removed_;
};

}  // namespace blast::render
