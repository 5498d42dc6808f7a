// The errors of a finished study point against its answer: the L1 density error of a shock tube
// against the exact Riemann solution, and for a blast the shock radius and the radial density
// profile against Sedov-Taylor or the 1D radial reference solver.
//
// Methods with a grid (FVM, and the hybrid, whose cells hold the particles' deposit after every
// step) are measured on the grid; SPH alone on its active particles, weighted by m / rho.
#pragma once

#include <array>
#include <functional>
#include <optional>

#include "reference/radial_solver.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

namespace blast {

struct PointErrors {
  std::optional<double> density_l1;    ///< shock tubes: mean |rho - rho_exact|
  std::optional<double> shock_radius;  ///< blasts: |R - R_ref| / R_ref
  std::optional<double> profile_l1;    ///< blasts: mean |rho - rho_ref| / rho_0 in r < 1.2 R_ref
  double measured_radius = 0.0;        ///< blasts: R (radius of peak mean density)
};

/// The radial answer of a blast at the end time: density against radius, and the shock radius
/// to compare the measured one with.
struct RadialAnswer {
  std::function<double(double)> density;
  double shock_radius = 0.0;
  std::array<double, 2> center{0.0, 0.0};
  double ambient_density = 1.0;
  std::string name;  ///< "Sedov-Taylor", "radial solver, 20000 cells"
};

/// The Sedov-Taylor answer of a blast scene at `time` (energy of the first circle region).
[[nodiscard]] RadialAnswer sedov_answer(const Scene& scene, double time);

/// The blast centre of a scene: [probes] center, else the centre of its first circle region.
/// Throws std::invalid_argument when the scene has no circle region (no charge).
[[nodiscard]] std::array<double, 2> blast_charge_center(const Scene& scene);

/// The distance from `center` to the farthest corner of the scene's domain.
[[nodiscard]] double farthest_corner(const Scene& scene, std::array<double, 2> center);

/// The 1D radial solver at t = 0 on the scene's ambient gas and first circle region (the
/// charge), `cells` cells on [0, outer_radius]. Throws std::invalid_argument without a charge.
[[nodiscard]] RadialSolver radial_solver_of(const Scene& scene, int cells, double outer_radius);

/// The 1D radial solver from the scene's ambient gas and first circle region, run to `time` on
/// `cells` cells out to the farthest corner of the domain.
[[nodiscard]] RadialAnswer radial_solver_answer(const Scene& scene, double time, int cells);

/// The L1 density error of a shock tube (scene.reference.kind == riemann) at `time`.
[[nodiscard]] double tube_density_l1(const Scene& scene, const Simulation& simulation,
                                     double time);

/// Shock radius and profile errors of a blast against `answer`.
[[nodiscard]] PointErrors blast_errors(const Scene& scene, const Simulation& simulation,
                                       const RadialAnswer& answer);

}  // namespace blast
