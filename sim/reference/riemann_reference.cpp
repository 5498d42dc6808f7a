// See riemann_reference.hpp.
#include "reference/riemann_reference.hpp"

#include <cmath>
#include <stdexcept>

#include "fvm/grid.hpp"
#include "fvm/initial_conditions.hpp"
#include "riemann/exact.hpp"

namespace blast {

RiemannReference::RiemannReference(const Scene& scene)
    : along_x_(scene.reference.direction != "y"),
      position_(scene.reference.position),
      gamma_(scene.gamma) {
  if (scene.reference.kind != ReferenceKind::riemann) {
    throw std::invalid_argument("scene " + scene.name + " has no Riemann reference");
  }
  // Sample the initial state just either side of the discontinuity, mid-way across the domain.
  const double span = along_x_ ? scene.domain.x_max - scene.domain.x_min
                               : scene.domain.y_max - scene.domain.y_min;
  const double epsilon = 1e-9 * span;
  const double across = along_x_ ? 0.5 * (scene.domain.y_min + scene.domain.y_max)
                                 : 0.5 * (scene.domain.x_min + scene.domain.x_max);
  auto side = [&](double s) {
    const Primitive q = along_x_ ? state_at(scene, s, across) : state_at(scene, across, s);
    return along_x_ ? RiemannState{q.density, q.velocity_x, q.velocity_y, q.pressure}
                    : RiemannState{q.density, q.velocity_y, q.velocity_x, q.pressure};
  };
  left_ = side(position_ - epsilon);
  right_ = side(position_ + epsilon);
}

Primitive RiemannReference::at(double x, double y, double t) const {
  const double s = ((along_x_ ? x : y) - position_) / t;
  const RiemannState q = exact_sample(left_, right_, gamma_, s);
  return along_x_ ? Primitive{q.density, q.normal_velocity, q.tangential_velocity, q.pressure}
                  : Primitive{q.density, q.tangential_velocity, q.normal_velocity, q.pressure};
}

double density_l1_error(const Scene& scene, const GridGeometry& g, const ConservedFields& fields,
                        double time) {
  const RiemannReference reference(scene);
  double sum = 0.0;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const double exact = reference.at(g.x_center(i), g.y_center(j), time).density;
      sum += std::abs(fields.density[g.index(i, j)] - exact);
    }
  }
  return sum / (static_cast<double>(g.nx) * g.ny);
}

}  // namespace blast
