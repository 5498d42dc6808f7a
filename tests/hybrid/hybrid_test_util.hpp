// Scenes built in code for the hybrid tests, so that they do not depend on the scene files.
#pragma once

#include "../sph/sph_test_util.hpp"
#include "hybrid/hybrid_simulation.hpp"

namespace blast::testing {

/// The SPH tube of tube_scene() run by the hybrid: coarse cells of beta x the particle spacing,
/// a strip four coarse cells high (the FVM needs as many cells as ghost cells), periodic across.
inline Scene hybrid_tube_scene(double x_min, double x_max, double x0, double spacing, int beta,
                               GasState left, GasState right, double end_time,
                               double gamma = 1.4) {
  Scene s = tube_scene(x_min, x_max, x0, spacing, left, right, end_time, gamma);
  s.method = Method::hybrid;
  s.hybrid.beta = beta;
  s.domain.cell_size = beta * spacing;
  s.domain.y_max = 4.0 * s.domain.cell_size;
  return s;
}

}  // namespace blast::testing

namespace blast::testing {

/// The quarter x, y > 0 of the cylindrical Sedov blast (E = 1 per unit length, rho = 1,
/// p = 1e-5, t = 0.1, Sedov-Taylor R = 0.3195) run by the hybrid: coarse cells of 1/32, particles
/// of 1/128 (as the SPH Sedov test) at beta 4, reflecting walls on the axes. `closed` makes the
/// two far sides reflecting too (a closed box, for the conservation test).
inline Scene hybrid_sedov_quarter(bool closed = false) {
  Scene s;
  s.name = "sedov-hybrid-quarter";
  s.method = Method::hybrid;
  s.domain.x_min = s.domain.y_min = 0.0;
  s.domain.x_max = s.domain.y_max = 0.5;
  s.domain.cell_size = 1.0 / 32.0;
  const BoundaryKind far = closed ? BoundaryKind::reflect : BoundaryKind::outflow;
  s.domain.boundary = {BoundaryKind::reflect, far, BoundaryKind::reflect, far};
  s.ambient = {1.0, 0.0, 0.0, 1e-5};
  Region charge;
  charge.shape = RegionShape::circle;
  charge.center = {0.0, 0.0};
  charge.radius = 0.01;
  charge.state = {1.0, 0.0, 0.0, 1.0};
  charge.energy = 0.25;
  charge.subsamples = 32;
  s.regions.push_back(charge);
  s.sph.conduction_g1 = 0.1;  // PySPH's Sedov example, as the SPH Sedov test
  s.hybrid.beta = 4;
  s.time.end_time = 0.1;
  return s;
}

}  // namespace blast::testing
