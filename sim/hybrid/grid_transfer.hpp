// Steps 5 and 7 of the hybrid coupling (Myers et al. 2024, sec. 4, Fig. 4): values move between
// the FVM cell centres and the SPH particles with the bilinear ("cloud-in-cell", tent) weights
// of the four cell centres nearest a particle.
//
//  - FVM -> particle, Eq. 23: f(x) = sum over the four centres a of w_a f_a, with
//    w_a = (1 - |x - x_a| / dx)(1 - |y - y_a| / dy). (The paper's code takes one corner's value
//    from the wrong cell; this form reproduces every linear field exactly, which a test checks.)
//  - particle -> FVM, Eq. 24 (`primitive_average`): f_a = sum_i w_ia f_i / sum_i w_ia, the
//    weighted mean of the particles' primitive values, written into the SPH-active cells.
//  - particle -> FVM, `conservative`: U_a = sum_i w_ia (m_i, m_i v_i, m_i E_i) / A_cell, the
//    particles' mass, momentum and total energy spread with the same weights. Every particle
//    deposits its whole content (the weights of a particle sum to 1), so the deposited totals
//    equal the particles' totals to round-off.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "eos/ideal_gas.hpp"
#include "fvm/grid.hpp"
#include "hybrid/grid_sides.hpp"

namespace blast::hybrid {

/// The four nearest cell centres of a point and their bilinear weights (they sum to 1). The
/// corner cell is (i, j); the others are (i+1, j), (i, j+1), (i+1, j+1). Near the domain edge
/// i or j may be -1 or n - 1 + 1: ghost cells, which the boundary conditions fill.
struct Stencil {
  int i = 0, j = 0;
  std::array<double, 4> weight{};  ///< (i, j), (i+1, j), (i, j+1), (i+1, j+1)
};
[[nodiscard]] Stencil bilinear_stencil(const GridGeometry& geometry, double x, double y);

/// Eq. 23 for one field (ghost cells must be filled).
[[nodiscard]] double interpolate(const GridGeometry& geometry, const CellField& field, double x,
                                 double y);

/// Eq. 23 for the primitive state.
[[nodiscard]] Primitive interpolate_primitive(const GridGeometry& geometry,
                                              const PrimitiveFields& primitives, double x,
                                              double y);

/// The particles that deposit, as plain arrays of length `count`.
struct DepositingParticles {
  std::size_t count = 0;
  const double* x = nullptr;
  const double* y = nullptr;
  const double* velocity_x = nullptr;
  const double* velocity_y = nullptr;
  const double* density = nullptr;
  const double* pressure = nullptr;
  const double* mass = nullptr;
  const double* internal_energy = nullptr;  ///< specific e
  const double* smoothing_length = nullptr;  ///< h, read by the kernel weights only
};

/// The kernel weights (HybridDepositWeights::kernel): particle i's share of a cell is the
/// integral over the cell of its Gaussian W(r, h_i) of Eq. 22 (cut at 3 h along each axis and
/// normalised, so that its shares sum to 1), with h_i capped at `max_smoothing_length`. Off by
/// default: the tent weights.
///
/// Why: the tent weights alias where the particles are sparse. A lattice of spacing s gives a
/// cell of width dx the tent sum dx/s (1 + 2 sinc^2(dx/s) cos(...) + ...): Toro's test 1 lays its
/// rarefied plateau at 0.0117 for cells of 0.02, sinc^2(1.71) = 2.2 %, and the coarse cells
/// there held 0.410-0.450 for 0.4263 while the particles' own densities were within 0.5 %. The
/// Gaussian of the particles' own h (1.5 spacings) has no such term (exp(-pi^2 h^2 / s^2 ...)
/// ~ 1e-10), whatever the ratio of spacing and cell; its width follows the particles, narrow at
/// a shock, and the cap keeps it inside the boundary ring (boundary_width cells), beyond which
/// no particle fills the active cells' share.
struct DepositKernel {
  bool enabled = false;
  double max_smoothing_length = 0.0;
};

/// Sums over the particles, per interior cell, of the tent (or kernel) weights and weighted
/// quantities.
/// Weights that fall on ghost cells (particles near the domain edge) go to the interior cell
/// they stand for across a periodic side, to their mirror-image cell across a reflecting side
/// with the normal velocity reversed (the mirror particle's share), and are folded back onto
/// the edge cell beyond an outflow side, so nothing is lost (and a uniform lattice gives every
/// cell the same weight).
struct Deposit {
  std::vector<double> weight;  ///< sum_i w_ia, [ny][nx]
  // primitive_average: sum_i w_ia f_i
  std::vector<double> density, velocity_x, velocity_y, pressure;
  // conservative: sum_i w_ia (m, m v, m E) / A_cell
  std::vector<double> mass, momentum_x, momentum_y, energy;
};

[[nodiscard]] Deposit deposit_particles(const GridGeometry& geometry,
                                        const DepositingParticles& particles, GridSides sides = {},
                                        DepositKernel kernel = {});

}  // namespace blast::hybrid
