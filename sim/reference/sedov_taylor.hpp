// The cylindrical (2D) Sedov-Taylor point blast: a strong shock of radius
// R(t) = (E t^2 / (alpha rho0))^(1/4) driven by the energy E per unit length released at r = 0
// in gas of density rho0 (Sedov 1959, ch. IV; Kamm & Timmes 2007, LA-UR-07-2849).
//
// The self-similar profile is computed here, not tabulated: with xi = r / R, v = R' U(xi),
// rho = rho0 Omega(xi), p = rho0 R'^2 P(xi) and R ~ t^(1/2), the Euler equations become three
// ODEs in xi (derived in sedov_taylor.cpp), integrated from the strong-shock jump at xi = 1
// inwards with RK4. The energy integral E = (pi/2) rho0 R^4 / t^2 int_0^1 xi (Omega U^2 / 2 +
// P / (gamma - 1)) dxi gives alpha = (pi / 2) int(...): 0.984 for gamma = 1.4 (a test checks it).
#pragma once

#include <vector>

#include "eos/ideal_gas.hpp"

namespace blast {

class SedovTaylorSolution {
 public:
  SedovTaylorSolution(double gamma, double energy_per_length, double ambient_density,
                      double ambient_pressure = 0.0);

  [[nodiscard]] double alpha() const { return alpha_; }
  [[nodiscard]] double shock_radius(double time) const;
  /// The state at distance r from the centre at time t > 0 (radial velocity `velocity_x`,
  /// `velocity_y` = 0); the ambient gas outside the shock.
  [[nodiscard]] Primitive at_radius(double r, double time) const;

 private:
  double gamma_, energy_, density_, ambient_pressure_;
  double alpha_ = 0.0;
  // The profile on a grid of xi from 1 (the shock) down to near 0, decreasing.
  std::vector<double> xi_, velocity_, density_ratio_, pressure_;
};

/// alpha(gamma) of the cylindrical blast.
[[nodiscard]] double sedov_cylindrical_alpha(double gamma);

[[nodiscard]] double sedov_taylor_radius(double energy_per_length, double ambient_density,
                                         double time, double gamma);

}  // namespace blast
