// Scenes built in code for the SPH tests (so that they do not depend on the scene files), and a
// runner. Shock tubes are strips one particle high, periodic across: the flow stays exactly
// one-dimensional (every row is the same), which is the fair comparison with PySPH's 1D runs and
// costs a few hundred particles.
#pragma once

#include <cmath>

#include "run/run_loop.hpp"
#include "scene/scene.hpp"
#include "sph/sph_simulation.hpp"

namespace blast::testing {

/// A Riemann problem along x on [x_min, x_max] with the discontinuity at x0, one row of particles
/// of spacing dx, frozen boundary particles at the ends.
inline Scene tube_scene(double x_min, double x_max, double x0, double dx, GasState left,
                        GasState right, double end_time, double gamma = 1.4) {
  Scene s;
  s.name = "tube";
  s.method = Method::sph;
  s.gamma = gamma;
  s.domain.x_min = x_min, s.domain.x_max = x_max;
  s.domain.y_min = 0.0, s.domain.y_max = dx;
  s.domain.cell_size = dx;
  s.domain.boundary = {BoundaryKind::outflow, BoundaryKind::outflow, BoundaryKind::periodic,
                       BoundaryKind::periodic};
  s.ambient = left;
  Region r;
  r.shape = RegionShape::half_plane;
  r.point = {x0, 0.0};
  r.normal = {1.0, 0.0};
  r.state = right;
  s.regions.push_back(r);
  s.time.end_time = end_time;
  s.reference.kind = ReferenceKind::riemann;
  s.reference.direction = "x";
  s.reference.position = x0;
  return s;
}

/// Runs a scene to its end time with no observers.
inline RunSummary run_to_end(const Scene& scene, Simulation& simulation) {
  return run_simulation(scene, simulation, {});
}

}  // namespace blast::testing
