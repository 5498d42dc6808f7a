// The scene model's small helpers: cell counts and the scene-file names of its enumerations.
#include "scene/scene.hpp"

#include <cmath>

namespace blast {

int Domain::cells_x() const {
  return static_cast<int>(std::llround((x_max - x_min) / cell_size));
}
int Domain::cells_y() const {
  return static_cast<int>(std::llround((y_max - y_min) / cell_size));
}

std::string_view boundary_name(BoundaryKind kind) {
  switch (kind) {
    case BoundaryKind::outflow:
      return "outflow";
    case BoundaryKind::reflect:
      return "reflect";
    case BoundaryKind::periodic:
      return "periodic";
  }
  return "outflow";
}

std::string_view region_shape_name(RegionShape shape) {
  switch (shape) {
    case RegionShape::half_plane:
      return "half-plane";
    case RegionShape::box:
      return "box";
    case RegionShape::circle:
      return "circle";
  }
  return "box";
}

std::string_view reference_kind_name(ReferenceKind kind) {
  switch (kind) {
    case ReferenceKind::none:
      return "none";
    case ReferenceKind::riemann:
      return "riemann";
    case ReferenceKind::sedov:
      return "sedov";
  }
  return "none";
}

std::string_view method_name(Method method) {
  switch (method) {
    case Method::fvm:
      return "fvm";
    case Method::sph:
      return "sph";
    case Method::hybrid:
      return "hybrid";
  }
  return "fvm";
}

}  // namespace blast
