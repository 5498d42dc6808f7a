// Diagnostics measured on particles, the counterparts of run/probes for the grid: the radial
// density profile of a blast (for shock_radius()) and the L1 density error of a shock tube.
// Only active particles count: frozen boundary layers lie outside the domain.
#pragma once

#include <array>
#include <functional>

#include "run/probes.hpp"
#include "run/simulation.hpp"

namespace blast::sph {

/// Mean density of the active particles in rings of width `bin_width` around `center`.
[[nodiscard]] RadialProfile radial_density_profile(const ParticleView& particles,
                                                   std::array<double, 2> center, double bin_width);

/// Volume-weighted mean |rho - rho_exact(x, y)| over the active particles with x in
/// [x_low, x_high], volume m / rho: sum (m/rho) |rho - rho_exact| / sum (m/rho). On a tube of
/// unit length this is PySPH's sum_i (m_i / rho_i) |rho_i - rho_exact| of a 1D run.
[[nodiscard]] double density_l1_error(const ParticleView& particles,
                                      const std::function<double(double, double)>& exact_density,
                                      double x_low, double x_high);

/// Largest density of the active particles and its distance from `center`.
[[nodiscard]] PeakDensity peak_density(const ParticleView& particles, std::array<double, 2> center);

}  // namespace blast::sph
