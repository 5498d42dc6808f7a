// Quadrant symmetry of a blast centred in the domain: with [domain] symmetry = "quadrant" only
// the quadrant x >= cx, y >= cy of the domain is simulated, (cx, cy) its centre, with reflecting
// walls on the two inner sides. A reflecting wall mirrors the gas across it (fvm/boundary.hpp,
// sph/ghosts.hpp), which is what the other three quadrants of a mirror-symmetric problem do, so
// the quadrant's cells are those of the full domain to round-off, at a quarter of the cost.
// The scene keeps the full domain (Scene::domain); the methods build on simulated_domain().
#pragma once

#include "scene/scene.hpp"

namespace blast {

/// The domain the methods simulate: `domain` itself, or its upper-right quadrant with reflecting
/// walls on the low x and low y sides (the mirror planes through the centre).
[[nodiscard]] Domain simulated_domain(const Domain& domain);

/// How many mirror copies of the simulated domain make the full domain: 1, or 4 for a quadrant.
/// The area a region covers in the full domain is this many times its area on the quadrant.
[[nodiscard]] int symmetry_copies(const Domain& domain);

}  // namespace blast
