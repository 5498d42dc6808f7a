// Ideal-gas (gamma-law) equation of state and the conserved <-> primitive conversion.
//
// This is the one place where the code converts between conserved variables
// U = (rho, rho u, rho v, rho E) and primitive variables q = (rho, u, v, p) for the 2D Euler
// equations (Toro, "Riemann Solvers and Numerical Methods for Fluid Dynamics", 3rd ed., sec. 3.1).
// There are no hidden floors here: a non-positive density or pressure is passed through so that
// the caller can detect it and stop the run (see fvm/health_check). Floors, where a scheme needs
// them (e.g. reconstructed face states), are applied and counted by that scheme.
#pragma once

#include <cmath>

namespace blast {

/// Primitive state of one cell or particle: density, velocity, pressure.
struct Primitive {
  double density = 0.0;
  double velocity_x = 0.0;
  double velocity_y = 0.0;
  double pressure = 0.0;
};

/// Conserved state of one cell: mass, momentum and total energy per unit volume.
struct Conserved {
  double density = 0.0;
  double momentum_x = 0.0;
  double momentum_y = 0.0;
  double energy = 0.0;  ///< total energy per unit volume, rho (e + |u|^2 / 2)
};

/// The gamma-law gas p = (gamma - 1) rho e.
struct IdealGas {
  double gamma = 1.4;

  [[nodiscard]] double pressure(double density, double specific_internal_energy) const {
    return (gamma - 1.0) * density * specific_internal_energy;
  }
  [[nodiscard]] double specific_internal_energy(double density, double pressure) const {
    return pressure / ((gamma - 1.0) * density);
  }
  [[nodiscard]] double sound_speed(double density, double pressure) const {
    return std::sqrt(gamma * pressure / density);
  }

  /// rho E = p / (gamma - 1) + rho |u|^2 / 2
  [[nodiscard]] Conserved to_conserved(const Primitive& q) const {
    const double kinetic =
        0.5 * q.density * (q.velocity_x * q.velocity_x + q.velocity_y * q.velocity_y);
    return {q.density, q.density * q.velocity_x, q.density * q.velocity_y,
            q.pressure / (gamma - 1.0) + kinetic};
  }

  /// p = (gamma - 1) (rho E - |rho u|^2 / (2 rho))
  [[nodiscard]] Primitive to_primitive(const Conserved& u) const {
    const double velocity_x = u.momentum_x / u.density;
    const double velocity_y = u.momentum_y / u.density;
    const double kinetic = 0.5 * (u.momentum_x * velocity_x + u.momentum_y * velocity_y);
    return {u.density, velocity_x, velocity_y, (gamma - 1.0) * (u.energy - kinetic)};
  }
};

}  // namespace blast
