// The exact solution of a scene that is a 1D Riemann problem (shock tubes, Toro's tests): the
// left and right states are read off the scene on either side of the reference position, and
// the exact solver (riemann/exact) is sampled at (x - position) / t.
#pragma once

#include "eos/ideal_gas.hpp"
#include "fvm/grid.hpp"
#include "riemann/riemann_types.hpp"
#include "scene/scene.hpp"

namespace blast {

class RiemannReference {
 public:
  /// Requires scene.reference.kind == riemann.
  explicit RiemannReference(const Scene& scene);
  /// The exact primitive state at (x, y) and time t > 0.
  [[nodiscard]] Primitive at(double x, double y, double t) const;

 private:
  bool along_x_;
  double position_;
  double gamma_;
  RiemannState left_, right_;
};

/// Mean absolute density error (1/A) sum |rho - rho_exact| dA over the interior cells, against
/// the exact solution at the cell centres.
[[nodiscard]] double density_l1_error(const Scene& scene, const GridGeometry& geometry,
                                      const ConservedFields& fields, double time);

}  // namespace blast
