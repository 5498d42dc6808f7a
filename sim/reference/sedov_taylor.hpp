// The cylindrical (2D planar-symmetric) Sedov-Taylor point blast: shock radius
// R(t) = (E t^2 / (alpha rho0))^(1/4) for blast energy E per unit length in gas of density rho0
// (Sedov 1959; Kamm & Timmes 2007, "On efficient generation of numerically robust Sedov
// solutions", LA-UR-07-2849, table for j = 2). alpha = 0.984 for gamma = 1.4.
#pragma once

namespace blast {

/// alpha(gamma) of the cylindrical blast. Only gamma = 1.4 is tabulated here; other values
/// throw std::invalid_argument rather than return a wrong constant.
[[nodiscard]] double sedov_cylindrical_alpha(double gamma);

[[nodiscard]] double sedov_taylor_radius(double energy_per_length, double ambient_density,
                                         double time, double gamma);

}  // namespace blast
