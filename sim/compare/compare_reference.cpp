// See compare_reference.hpp.
#include "compare/compare_reference.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "compare/compare_analysis.hpp"
#include "reference/sedov_taylor.hpp"
#include "scene/section_io.hpp"
#include "study/accuracy.hpp"

namespace blast {

const Scene& reference_scene(const Compare& compare) {
  for (Method m : compare.methods) {
    auto it = compare.scenes.find(m);
    if (it != compare.scenes.end()) return it->second;
  }
  throw std::invalid_argument("the reference needs a method scene for its charge");
}

double reference_outer_radius(const Compare& compare) {
  if (compare.reference_radius) return *compare.reference_radius;
  double far = 0.0;
  for (const auto& [m, scene] : compare.scenes) {
    far = std::max(far, farthest_corner(scene, blast_charge_center(scene)));
  }
  return far;
}

std::string reference_inputs(const Compare& compare) {
  const Scene& s = reference_scene(compare);
  const Region* charge = nullptr;
  for (const Region& r : s.regions) {
    if (r.shape == RegionShape::circle && !charge) charge = &r;
  }
  std::ostringstream out;
  out << "radial solver\ncells " << compare.reference_cells << "\nouter_radius "
      << toml_real(reference_outer_radius(compare)) << "\ngamma " << toml_real(s.gamma)
      << "\nambient " << toml_real(s.ambient.density) << " " << toml_real(s.ambient.pressure);
  if (charge) {
    out << "\ncharge " << toml_real(charge->radius) << " " << toml_real(charge->state.density)
        << " " << toml_real(charge->state.pressure);
  }
  out << "\ncurve_samples " << compare.curve_samples << "\nend " << toml_real(compare.end_time)
      << "\ntimes";
  for (double t : compare.times) out << " " << toml_real(t);
  out << "\n";
  return out.str();
}

namespace {

/// E per unit length of the first circle region; NaN without one.
double charge_energy(const Scene& scene) {
  for (const Region& r : scene.regions) {
    if (r.shape != RegionShape::circle) continue;
    return r.energy ? *r.energy
                    : r.state.pressure / (scene.gamma - 1.0) * std::numbers::pi * r.radius *
                          r.radius;
  }
  return NAN;
}

}  // namespace

double sedov_radius_of(const Scene& scene, double time) {
  const double energy = charge_energy(scene);
  if (!std::isfinite(energy)) return NAN;
  return sedov_taylor_radius(energy, scene.ambient.density, time, scene.gamma);
}

std::vector<double> sedov_density_of(const Scene& scene, double time,
                                     const std::vector<double>& radii) {
  std::vector<double> out;
  const double energy = charge_energy(scene);
  if (!std::isfinite(energy)) return out;
  const SedovTaylorSolution sedov(scene.gamma, energy, scene.ambient.density,
                                  scene.ambient.pressure);
  for (double r : radii) out.push_back(sedov.at_radius(r, time).density);
  return out;
}

double profile_peak_density(const RadialProfile1D& profile) {
  return profile.density.empty()
             ? NAN
             : *std::max_element(profile.density.begin(), profile.density.end());
}

ReferenceResult run_reference(const Compare& compare,
                              const std::function<void(double, double)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  const Scene& scene = reference_scene(compare);
  ReferenceResult result;
  result.cells = compare.reference_cells;
  result.outer_radius = reference_outer_radius(compare);
  RadialSolver solver = radial_solver_of(scene, result.cells, result.outer_radius);
  for (double t : sample_times(compare.end_time, compare.curve_samples, compare.times)) {
    solver.advance_to(t);
    const RadialProfile1D profile = solver.profile();
    result.curves.time.push_back(t);
    result.curves.peak_density.push_back(profile_peak_density(profile));
    result.curves.shock_radius.push_back(solver.peak_density_radius());
    result.curves.sedov_radius.push_back(sedov_radius_of(scene, t));
    for (double report : compare.times) {
      if (std::abs(report - t) <= 1e-9 * t) result.profiles.push_back(profile);
    }
    if (progress) {
      progress(t, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
  }
  result.steps = solver.steps();
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace blast
