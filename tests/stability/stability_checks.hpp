// Checks shared by the stability tests (issue 8, "Hard cases"): every cell and particle of a
// finished run is physical, and the shock tubes they all run (Toro's five, LeBlanc) with their
// conservation bookkeeping through the two open ends.
#pragma once

#include <catch2/catch.hpp>
#include <cmath>

#include "run/simulation.hpp"
#include "scene/scene.hpp"

namespace blast::stability {

/// Every interior cell and every particle: finite, density and pressure positive. (The run
/// loop's health check stops a run at the first bad step; this checks the state it ended in,
/// cells and particles both, for the hybrid too.)
inline void require_physical(const Simulation& simulation) {
  if (const auto grid = simulation.grid()) {
    const GridGeometry& g = *grid->geometry;
    const ConservedFields& u = *grid->conserved;
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t k = g.index(i, j);
        const Primitive q = simulation.gas().to_primitive(
            {u.density[k], u.momentum_x[k], u.momentum_y[k], u.energy[k]});
        INFO("cell (" << i << ", " << j << "): density " << q.density << ", pressure "
                      << q.pressure << ", velocity " << q.velocity_x << ", " << q.velocity_y);
        REQUIRE(std::isfinite(q.velocity_x));
        REQUIRE(std::isfinite(q.velocity_y));
        REQUIRE(q.density > 0.0);
        REQUIRE(q.pressure > 0.0);
        REQUIRE(std::isfinite(q.density));
        REQUIRE(std::isfinite(q.pressure));
      }
    }
  }
  if (const auto particles = simulation.particles()) {
    const ParticleView& p = *particles;
    for (std::size_t n = 0; n < p.count; ++n) {
      INFO("particle " << p.id[n] << " at (" << p.position_x[n] << ", " << p.position_y[n]
                       << "): density " << p.density[n] << ", pressure " << p.pressure[n]);
      REQUIRE(std::isfinite(p.position_x[n]));
      REQUIRE(std::isfinite(p.position_y[n]));
      REQUIRE(std::isfinite(p.velocity_x[n]));
      REQUIRE(std::isfinite(p.velocity_y[n]));
      REQUIRE(p.density[n] > 0.0);
      REQUIRE(p.pressure[n] > 0.0);
      REQUIRE(std::isfinite(p.density[n]));
      REQUIRE(std::isfinite(p.pressure[n]));
    }
  }
}

/// A Riemann problem on [0, length] with the discontinuity at `interface`.
struct ShockTube {
  const char* name;
  GasState left, right;
  double length, interface, end_time, gamma;
  int cells;  ///< cells (FVM) or particles (SPH, hybrid) along the tube
};

// Toro (2009), Table 4.1 and the end times of sec. 4.3.3. Test 3's rarefaction head reaches
// x = 0.05 by t = 0.012, close enough to the left end for its numerical smear to touch the
// boundary flux, so test 3 gets a longer tube (the same waves, 0.1 more room on each side).
inline constexpr ShockTube k_toro[] = {
    {"toro-1", {1.0, 0.0, 0.0, 1.0}, {0.125, 0.0, 0.0, 0.1}, 1.0, 0.5, 0.25, 1.4, 200},
    {"toro-2", {1.0, -2.0, 0.0, 0.4}, {1.0, 2.0, 0.0, 0.4}, 1.0, 0.5, 0.15, 1.4, 200},
    {"toro-3", {1.0, 0.0, 0.0, 1000.0}, {1.0, 0.0, 0.0, 0.01}, 1.2, 0.6, 0.012, 1.4, 240},
    {"toro-4", {1.0, 0.0, 0.0, 0.01}, {1.0, 0.0, 0.0, 100.0}, 1.0, 0.5, 0.035, 1.4, 200},
    {"toro-5",
     {5.99924, 19.5975, 0.0, 460.894},
     {5.99242, -6.19633, 0.0, 46.0950},
     1.0,
     0.5,
     0.035,
     1.4,
     200},
};

/// LeBlanc: gamma 5/3, rho e = 0.1 | 1e-10 on [0, 9] with the interface at 3, t = 6 (Loubere &
/// Shashkov 2005); p = (gamma - 1) rho e.
inline constexpr ShockTube k_leblanc{"leblanc",
                                     {1.0, 0.0, 0.0, (5.0 / 3.0 - 1.0) * 0.1},
                                     {1e-3, 0.0, 0.0, (5.0 / 3.0 - 1.0) * 1e-10},
                                     9.0,
                                     3.0,
                                     6.0,
                                     5.0 / 3.0,
                                     900};

/// The flux of a uniform state through a face of normal +x (along_x) or +y.
inline Totals uniform_flux(const GasState& q, double gamma, bool along_x) {
  const double un = along_x ? q.velocity_x : q.velocity_y;
  const double energy =
      q.pressure / (gamma - 1.0) +
      0.5 * q.density * (q.velocity_x * q.velocity_x + q.velocity_y * q.velocity_y);
  Totals f;
  f.mass = q.density * un;
  f.momentum_x = q.density * un * q.velocity_x + (along_x ? q.pressure : 0.0);
  f.momentum_y = q.density * un * q.velocity_y + (along_x ? 0.0 : q.pressure);
  f.energy = un * (energy + q.pressure);
  return f;
}

/// Largest relative departure of `after` from `before` changed by the constant fluxes of the
/// two initial states through the ends of a tube of cross-section `width` over `time` (the
/// waves have not reached the ends): d(total)/dt = -width (F(U_right) - F(U_left)). Momentum is
/// measured against mass x sqrt(energy / mass).
struct TubeBalance {
  double mass = 0.0, momentum = 0.0, energy = 0.0;
};
inline TubeBalance tube_balance(const Totals& before, const Totals& after, const GasState& left,
                                const GasState& right, double gamma, bool along_x, double width,
                                double time) {
  const Totals fl = uniform_flux(left, gamma, along_x), fr = uniform_flux(right, gamma, along_x);
  auto expected = [&](double b, double l, double r) { return b - time * width * (r - l); };
  const double momentum_scale = before.mass * std::sqrt(before.energy / before.mass);
  TubeBalance e;
  e.mass = std::abs(after.mass - expected(before.mass, fl.mass, fr.mass)) / before.mass;
  e.energy = std::abs(after.energy - expected(before.energy, fl.energy, fr.energy)) / before.energy;
  e.momentum = std::max(
      std::abs(after.momentum_x - expected(before.momentum_x, fl.momentum_x, fr.momentum_x)),
      std::abs(after.momentum_y - expected(before.momentum_y, fl.momentum_y, fr.momentum_y))) /
               momentum_scale;
  return e;
}

}  // namespace blast::stability
