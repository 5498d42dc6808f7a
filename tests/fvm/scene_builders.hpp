// Scenes built in code for the FVM tests, so that the tests do not depend on the scene files.
#pragma once

#include <cmath>

#include "run/fvm_simulation.hpp"
#include "run/run_loop.hpp"
#include "scene/scene.hpp"

namespace blast::testing {

/// Sod's shock tube (Sod 1978) along x or y: rho 1, p 1 | rho 0.125, p 0.1 at 0.5, t = 0.2.
inline Scene sod_scene(int cells, bool along_x, SlopeLimiter limiter = SlopeLimiter::mc) {
  Scene s;
  s.name = along_x ? "sod-x" : "sod-y";
  const double dx = 1.0 / cells;
  s.domain.x_min = 0.0;
  s.domain.y_min = 0.0;
  s.domain.x_max = along_x ? 1.0 : 4 * dx;
  s.domain.y_max = along_x ? 4 * dx : 1.0;
  s.domain.cell_size = dx;
  s.ambient = {1.0, 0.0, 0.0, 1.0};
  Region right;
  right.shape = RegionShape::half_plane;
  right.point = along_x ? std::array<double, 2>{0.5, 0.0} : std::array<double, 2>{0.0, 0.5};
  right.normal = along_x ? std::array<double, 2>{1.0, 0.0} : std::array<double, 2>{0.0, 1.0};
  right.state = {0.125, 0.0, 0.0, 0.1};
  s.regions.push_back(right);
  s.fvm.limiter = limiter;
  s.time.end_time = 0.2;
  s.reference.kind = ReferenceKind::riemann;
  s.reference.direction = along_x ? "x" : "y";
  s.reference.position = 0.5;
  return s;
}

/// A cylindrical point blast of energy `energy` (per unit length) at `center` in a box.
inline Scene blast_scene(int cells, double energy, double end_time) {
  Scene s;
  s.name = "blast";
  s.domain.cell_size = 1.0 / cells;
  s.ambient = {1.0, 0.0, 0.0, 1e-5};
  Region charge;
  charge.shape = RegionShape::circle;
  charge.center = {0.5, 0.5};
  charge.radius = 0.01;
  charge.state = {1.0, 0.0, 0.0, 1.0};
  charge.energy = energy;
  s.regions.push_back(charge);
  s.time.end_time = end_time;
  return s;
}

/// Runs a scene to its end time with no observers; fails the test on a numerical failure.
inline RunSummary run_to_end(const Scene& scene, FvmSimulation& simulation) {
  return run_simulation(scene, simulation, {});
}

}  // namespace blast::testing
