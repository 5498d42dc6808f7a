// The reference of a method comparison: the 1D radial (cylindrically symmetric) finite-volume
// solver (reference/radial_solver) on the same charge at a much finer resolution than any 2D
// run, advanced once through the report times, with its peak density and shock radius (radius
// of the density maximum) sampled on the way; and the cylindrical Sedov-Taylor radius and
// strong-shock density for the report's remark on where the two differ (issue 7).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "compare/compare.hpp"
#include "reference/radial_solver.hpp"

namespace blast {

struct ReferenceCurves {
  std::vector<double> time, peak_density, shock_radius, sedov_radius;
};

struct ReferenceResult {
  ReferenceCurves curves;                 ///< at sample_times(end, curve_samples, times)
  std::vector<RadialProfile1D> profiles;  ///< one per Compare::times
  int cells = 0;
  double outer_radius = 0.0;
  long steps = 0;
  double wall_seconds = 0.0;
};

/// The scene the reference takes its charge, ambient gas and gamma from: the first method's.
/// Throws std::invalid_argument when the comparison has no method scene.
[[nodiscard]] const Scene& reference_scene(const Compare& compare);

/// The outer radius of the reference grid (compare.reference_radius, else the farthest domain
/// corner of any method scene from the charge).
[[nodiscard]] double reference_outer_radius(const Compare& compare);

/// A text naming everything the reference depends on: a reference written with the same text
/// can be reused.
[[nodiscard]] std::string reference_inputs(const Compare& compare);

/// Runs the solver through the report times. `progress(time, wall_seconds)` is called after
/// every curve sample.
[[nodiscard]] ReferenceResult run_reference(
    const Compare& compare, const std::function<void(double, double)>& progress = {});

/// The Sedov-Taylor shock radius of the scene's charge at `time` (E per unit length = charge
/// pressure / (gamma - 1) x charge area).
[[nodiscard]] double sedov_radius_of(const Scene& scene, double time);

/// The Sedov-Taylor density at each radius at `time` (the self-similar profile).
[[nodiscard]] std::vector<double> sedov_density_of(const Scene& scene, double time,
                                                   const std::vector<double>& radii);

/// The peak density of the reference's profile (its largest cell value).
[[nodiscard]] double profile_peak_density(const RadialProfile1D& profile);

}  // namespace blast
