// The rules of [domain] symmetry = "quadrant" (domain/symmetry.hpp), checked by the scene
// parser: the quadrant is a quarter of the full problem only if the problem is its own mirror
// image across both centre lines of the domain.
#pragma once

#include "scene/scene.hpp"
#include "scene/section_io.hpp"

namespace blast {

/// The centre must be a cell face (even cell counts; `cells_ok`: the extents and cell size were
/// valid, so the counts can be told) and each axis must have the same boundary on both sides,
/// not periodic. Problems go to `in` ([domain]); returns whether there were none.
bool check_quadrant_domain(SectionReader& in, const Domain& d, bool cells_ok);

/// A region must be centred on the domain centre (circles, boxes; no half-planes) and at rest.
void check_quadrant_region(SectionReader& in, const Region& r, const Domain& d);

}  // namespace blast
