// See quadrant_rules.hpp.
#include "scene/quadrant_rules.hpp"

#include <array>
#include <string>

namespace blast {
namespace {

std::string pair_text(const std::array<double, 2>& v) {
  return "[" + format_real(v[0]) + ", " + format_real(v[1]) + "]";
}

}  // namespace

/// symmetry = "quadrant" simulates x >= cx, y >= cy with mirror walls through the centre: the
/// centre must be a cell face and the problem mirror-symmetric (the same boundary on both sides
/// of each axis). `cells_ok`: the extents and cell size were valid, so cell counts can be told.
bool check_quadrant_domain(SectionReader& in, const Domain& d, bool cells_ok) {
  bool ok = true;
  const char* side_keys[4] = {"boundary_x_low", "boundary_x_high", "boundary_y_low",
                              "boundary_y_high"};
  for (int axis = 0; axis < 2; ++axis) {
    const char* name = axis == 0 ? "x" : "y";
    const int cells = axis == 0 ? d.cells_x() : d.cells_y();
    if (cells_ok && cells % 2 != 0) {
      in.problem("symmetry", std::string("symmetry = \"quadrant\" needs an even number of cells "
                                         "along ") + name + " (the centre must be a cell face), got " +
                                 std::to_string(cells));
      ok = false;
    }
    const BoundaryKind low = d.boundary[2 * axis], high = d.boundary[2 * axis + 1];
    if (low == BoundaryKind::periodic) {
      in.problem("symmetry", std::string("symmetry = \"quadrant\" cannot be used with periodic ") +
                                 name + " sides");
      ok = false;
    } else if (low != high) {
      const char* key = in.given(side_keys[2 * axis]) ? side_keys[2 * axis] : side_keys[2 * axis + 1];
      in.problem(key, std::string("symmetry = \"quadrant\" needs the same boundary on both ") +
                          name + " sides (a mirror-symmetric problem), got " +
                          std::string(boundary_name(low)) + " (low) and " +
                          std::string(boundary_name(high)) + " (high)");
      ok = false;
    }
  }
  return ok;
}

/// With quadrant symmetry a region must be its own mirror image across both centre lines of
/// the domain, and at rest; else the quadrant is not a quarter of the full problem.
void check_quadrant_region(SectionReader& in, const Region& r, const Domain& d) {
  const double cx = 0.5 * (d.x_min + d.x_max), cy = 0.5 * (d.y_min + d.y_max);
  const std::string centre = pair_text({cx, cy});
  if (r.shape == RegionShape::half_plane) {
    in.problem("shape", "a half-plane is not mirror-symmetric: [domain] symmetry = \"quadrant\" "
                        "allows circles centred on " + centre + " and boxes centred on it");
  } else if (r.shape == RegionShape::circle && in.valid("center") && r.center != std::array{cx, cy}) {
    in.problem("center", "center = " + pair_text(r.center) + " must be the domain centre " + centre +
                             " with [domain] symmetry = \"quadrant\"");
  } else if (r.shape == RegionShape::box && in.valid("box") &&
             (r.box[0] - cx != cx - r.box[1] || r.box[2] - cy != cy - r.box[3])) {
    in.problem("box", "box must be centred on the domain centre " + centre +
                          " with [domain] symmetry = \"quadrant\"");
  }
  for (const char* key : {"velocity_x", "velocity_y"}) {
    const double v = std::string(key) == "velocity_x" ? r.state.velocity_x : r.state.velocity_y;
    if (v != 0.0 && in.valid(key)) {
      in.problem(key, std::string(key) + " = " + format_real(v) +
                          " must be 0 with [domain] symmetry = \"quadrant\"");
    }
  }
}

}  // namespace blast
