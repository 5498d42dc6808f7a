// Diagnostics measured on the state: conserved totals, the peak density and its radius, and the
// shock radius of a blast (from the azimuthally averaged radial density profile).
#pragma once

#include <array>
#include <vector>

#include "fvm/grid.hpp"
#include "run/simulation.hpp"

namespace blast {

struct RadialProfile {
  double bin_width = 0.0;
  std::vector<double> radius;   ///< bin centres
  std::vector<double> density;  ///< mean density of the cells whose centre falls in the bin
};

/// Mean density in rings of width `bin_width` around `center` (interior cells only).
[[nodiscard]] RadialProfile radial_density_profile(const GridGeometry& geometry,
                                                   const ConservedFields& fields,
                                                   std::array<double, 2> center, double bin_width);

struct PeakDensity {
  double density = 0.0;
  double radius = 0.0;  ///< distance of the densest cell from the centre
};
/// The densest ring of a radial profile (its mean density and the ring's centre radius).
[[nodiscard]] PeakDensity profile_peak(const RadialProfile& profile);
[[nodiscard]] PeakDensity peak_density(const GridGeometry& geometry, const ConservedFields& fields,
                                       std::array<double, 2> center);

/// The shock radius: the radius of the maximum of the azimuthally averaged density profile,
/// refined by the vertex of the parabola through the peak bin and its neighbours. The dense
/// shell sits right behind the shock, so this is the usual measure for blasts (the paper's "radius
/// of peak density"); it lies within about half a cell of the front. (A half-maximum crossing
/// of the smeared front was tried and lies about one cell outside the Sedov-Taylor radius at
/// every resolution, because the shell behind the front is a narrow spike.) Returns 0 when the
/// profile has no jump above 1% of the ambient density.
[[nodiscard]] double shock_radius(const RadialProfile& profile, double ambient_density);

}  // namespace blast
