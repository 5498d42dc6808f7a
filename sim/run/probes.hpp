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
[[nodiscard]] PeakDensity peak_density(const GridGeometry& geometry, const ConservedFields& fields,
                                       std::array<double, 2> center);

/// The shock radius: outside the peak of the radial profile, where the profile falls through
/// ambient + (peak - ambient) / 2 (linear interpolation between bins). 0 when the profile has no
/// jump above 1% of the ambient density.
[[nodiscard]] double shock_radius(const RadialProfile& profile, double ambient_density);

}  // namespace blast
