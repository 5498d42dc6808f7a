// A 1D finite-volume solver for cylindrically symmetric flow, the project's converged reference
// for the paper's blasts (issue 7: CTH is not available): the same initial charge, resolved on a
// radial grid far finer than any 2D run can afford.
//
// Equations (per unit length, radial velocity u): d/dt (rho, rho u, E) + (1/r) d/dr (r F) =
// (0, p / r, 0). The update is written on cell volumes V_i = pi (r_{i+1/2}^2 - r_{i-1/2}^2) and
// face areas A = 2 pi r:  U_i += -dt / V_i (A F)|_{i-1/2}^{i+1/2} + dt p_i (A_{i+1/2} -
// A_{i-1/2}) / V_i, so that gas at rest with uniform pressure stays exactly at rest (the
// geometric source balances the pressure fluxes). Space: piecewise-linear primitive
// reconstruction with the MC limiter, HLLC fluxes (riemann/hllc); time: the two-stage SSP
// Runge-Kutta (Heun) method; CFL 0.5. r = 0 is a reflecting axis; the outer end is outflow.
#pragma once

#include <vector>

#include "eos/ideal_gas.hpp"

namespace blast {

struct RadialProfile1D {
  std::vector<double> radius;  ///< cell centres
  std::vector<double> density, velocity, pressure;
};

class RadialSolver {
 public:
  /// `cells` cells on [0, outer_radius]; `initial(r)` gives the state at a cell centre as
  /// (rho, u_r, 0, p); a charge edge inside a cell is area-weighted over `subsamples` points.
  template <class Initial>
  RadialSolver(double gamma, double outer_radius, int cells, Initial&& initial,
               int subsamples = 16);

  /// Advances to `time` (steps clipped to land on it).
  void advance_to(double time);
  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] long steps() const { return steps_; }
  [[nodiscard]] RadialProfile1D profile() const;
  /// Mass and total energy per unit length.
  [[nodiscard]] double total_mass() const;
  [[nodiscard]] double total_energy() const;
  /// Radius of the density maximum (the shell behind the blast's shock).
  [[nodiscard]] double peak_density_radius() const;

 private:
  void set_cell(int i, const Conserved& u);
  /// dU/dt of every cell (the spatial operator), into rate_.
  void compute_rates(const std::vector<Conserved>& state);
  [[nodiscard]] double stable_time_step() const;

  IdealGas gas_;
  double dr_;
  int cells_;
  std::vector<double> face_area_;  ///< 2 pi r at the faces, cells + 1
  std::vector<double> volume_;     ///< per cell
  std::vector<Conserved> state_, stage_, rate_;
  double time_ = 0.0;
  long steps_ = 0;
};

template <class Initial>
RadialSolver::RadialSolver(double gamma, double outer_radius, int cells, Initial&& initial,
                           int subsamples)
    : gas_{gamma}, dr_(outer_radius / cells), cells_(cells) {
  face_area_.resize(static_cast<std::size_t>(cells) + 1);
  volume_.resize(static_cast<std::size_t>(cells));
  state_.resize(static_cast<std::size_t>(cells));
  const double two_pi = 6.283185307179586;
  for (int f = 0; f <= cells; ++f) face_area_[static_cast<std::size_t>(f)] = two_pi * f * dr_;
  for (int i = 0; i < cells; ++i) {
    const double r0 = i * dr_, r1 = (i + 1) * dr_;
    volume_[static_cast<std::size_t>(i)] = 0.5 * two_pi * (r1 * r1 - r0 * r0);
    // Volume-weighted average of the conserved state over the annulus (ring sub-samples).
    Conserved sum{};
    double weight = 0.0;
    for (int s = 0; s < subsamples; ++s) {
      const double r = r0 + (s + 0.5) * dr_ / subsamples;
      const Conserved u = gas_.to_conserved(initial(r));
      sum.density += r * u.density;
      sum.momentum_x += r * u.momentum_x;
      sum.energy += r * u.energy;
      weight += r;
    }
    set_cell(i, {sum.density / weight, sum.momentum_x / weight, 0.0, sum.energy / weight});
  }
}

}  // namespace blast
