// Step 7 of HybridSimulation (hybrid_simulation.hpp): the particles' deposit into the SPH-active
// cells, and for the conservative deposit its match to the FVM's budget, on the cells and on the
// active particles.
#include <algorithm>
#include <cmath>
#include <vector>

#include "hybrid/budget_mixing.hpp"
#include "hybrid/grid_transfer.hpp"
#include "hybrid/hybrid_simulation.hpp"  // the class; this file defines its step 7
#include "hybrid/injection_map.hpp"
#include "hybrid/region_codes.hpp"

namespace blast {

using namespace hybrid_codes;

// Step 7: particles -> SPH-active cells.
void HybridSimulation::deposit(const std::vector<std::int8_t>& region) {
  if (!sph_ || sph_->real_count() == 0) return;
  const GridGeometry& g = fvm_.geometry();
  const sph::ParticleArrays& p = sph_->particles();
  const bool conservative = params_.deposit == HybridDeposit::conservative;
  // Conservative deposits take every particle, so that the active cells next to the boundary
  // ring see full weights; Eq. 24 averages the active particles only, as the paper does.
  std::vector<double> x, y, vx, vy, rho, pr, m, e, h;
  const GridGeometry& grid = fvm_.geometry();
  const double x_max = grid.x_min + grid.nx * grid.dx, y_max = grid.y_min + grid.ny * grid.dy;
  for (std::size_t n = 0; n < sph_->real_count(); ++n) {
    if (!conservative && p.region[n] == kBoundary) continue;
    // The ring beyond an outflow side (lay_outflow_ring) is not the gas of any cell.
    const bool outside =
        p.x[n] < grid.x_min || p.x[n] > x_max || p.y[n] < grid.y_min || p.y[n] > y_max;
    if (outside) continue;
    x.push_back(p.x[n]), y.push_back(p.y[n]), vx.push_back(p.vx[n]), vy.push_back(p.vy[n]);
    rho.push_back(p.density[n]), pr.push_back(p.pressure[n]), m.push_back(p.mass[n]);
    e.push_back(p.energy[n]), h.push_back(p.h[n]);
  }
  // Kernel weights reach 3h: at most the boundary ring's width, so that an active cell next to
  // it gets its full share (no particle lies beyond the ring). With the blast scenes' one-cell
  // ring the cap is a third of a cell, narrower than the spacing of rarefied particles, and the
  // planar blast test (planar_blast_test.cpp, boundary_width 1) had L1 0.110 against the tent's
  // 0.053; uncapped, 0.17 (the active cells next to the ring short of mass). With a two-cell ring
  // there, 0.063 for both. Measured with the kernel weights on the other hybrid tests (24 Dec
  // 2026; tent in brackets): Toro 1-5 in particle_shock_tubes_test.cpp's kernel test; hybrid Sod
  // 3.34e-3 (3.28e-3), Sedov radius 0.3101 (0.3098), LeBlanc 0.0143 (0.0142), the outlet case
  // 4.1 / 5.6 / 6.7 % (3.9 / 5.5 / 5.2 %) with 24 quick re-entries (176), configuration 3's
  // diagonal asymmetry 9.9e-3 (3.6e-3); all without the hold of leaving cells (hold_fraction).
  hybrid::DepositKernel kernel;
  kernel.enabled = params_.deposit_weights == HybridDepositWeights::kernel;
  kernel.max_smoothing_length = params_.boundary_width * std::min(g.dx, g.dy) / 3.0;
  const hybrid::Deposit d =
      hybrid::deposit_particles(g,
                                {x.size(), x.data(), y.data(), vx.data(), vy.data(), rho.data(),
                                 pr.data(), m.data(), e.data(), h.data()},
                                sides_, kernel);

  ConservedFields& u = fvm_.conserved();
  // A cell takes the particles' values where their weights reach it (the weights of one
  // particle sum to 1; a full lattice gives beta^2 per cell); cells the particles have left keep
  // the FVM's values. Eq. 24's average needs a few particles (a quarter lattice). The
  // conservative deposit is the particles' content wherever it lands, so two particles' worth
  // of weight is enough: with the quarter lattice asked of it too, the blast centre's few hot
  // particles put part of their energy in skipped cells, the budget saw it as missing (0.3 % of
  // the region's energy per step in the hybrid Sedov test, 3 % at times) and the correction
  // pulled the shock back towards the coarse grid's. Hybrid Sedov radius (tests/hybrid), by the
  // weight asked: 4 (a quarter lattice) -3.2 %, 3 -3.0 %, 2 -2.6 %, 1 -1.9 %; but at 1 the
  // near-vacuum cells of Toro's test 2 and LeBlanc's tube take single particles' states (Toro 2
  // L1 0.078 -> 0.139; LeBlanc non-physical at step 19), at 2 neither changes.
  const double covered = conservative ? 2.0 : 0.25 * params_.beta * params_.beta;
  std::vector<std::size_t> cells;  // grid index of each updated cell
  std::vector<Conserved> fvm_state, sph_state;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * g.nx + i;
      if (region[c] != kCellActive || d.weight[c] < covered) continue;
      const std::size_t k = g.index(i, j);
      cells.push_back(k);
      fvm_state.push_back({u.density[k], u.momentum_x[k], u.momentum_y[k], u.energy[k]});
      if (conservative) {
        sph_state.push_back({d.mass[c], d.momentum_x[c], d.momentum_y[c], d.energy[c]});
      } else {
        const double w = d.weight[c];
        sph_state.push_back(fvm_.gas().to_conserved(
            {d.density[c] / w, d.velocity_x[c] / w, d.velocity_y[c] / w, d.pressure[c] / w}));
      }
    }
  }
  std::vector<Conserved> updated = sph_state;
  if (conservative) match_fvm_budget(fvm_state, sph_state, updated);
  for (std::size_t n = 0; n < cells.size(); ++n) {
    const std::size_t k = cells[n];
    u.density[k] = updated[n].density;
    u.momentum_x[k] = updated[n].momentum_x;
    u.momentum_y[k] = updated[n].momentum_y;
    u.energy[k] = updated[n].energy;
  }
  if (conservative) correct_active_particles(cells, sph_state, updated);
}

// The SPH and FVM totals of the active region differ a little every step (the FVM's fluxes
// through the region's edge are the conservation law's word; SPH gives the shape inside). The
// difference of each conserved quantity is given back to the cells where the SPH value differs
// from the FVM's in the needed direction, in proportion to that difference: each cell's value
// ends between the one it had and the FVM's, cells where the two agree (the quiet gas) are not
// touched, and the totals equal the FVM's to round-off. (A uniform rescaling of the region
// instead changes the quiet gas a little and the normalised flags see it: the SPH region then
// spread over a whole Sedov box.)
//
// Mass first, and the mass given or taken is gas: taken from a cell, it is the cell's own gas
// (its momentum and energy go in proportion); given to it, the FVM's gas (with the FVM state's
// momentum and energy per unit mass). Then the momentum and energy budgets are given back,
// measured from those states. Before, the mass was given alone and the momentum and energy
// budgets on their own; a signed budget can cancel where the mass budget does not: in Toro's
// test 2 the gas leaves both ends of the tube at -2 and +2, the boundary layer had laid 14-17 %
// too much mass into cells that had just turned active (junctions of drifted and newly laid
// lattices), the mass came off but the momenta of the two halves cancelled in the region's
// x-momentum budget and stayed, so the particles there were sped up by 0.29 and their specific
// internal energy cut by 59 %; the compression that followed piled up at the outflow ends (end
// cells 1.44 for 1.0). Measured before -> after (18 Dec 2026): L1 density of the hybrid Toro
// tests (tests/stability/particle_shock_tubes_test.cpp) 9.03e-3 -> 9.04e-3, 5.39e-2 ->
// 2.64e-2, 9.65e-2 -> 9.65e-2, 0.112 -> 0.112, 1.035 -> 0.924 (the coarse FVM alone: 7.77e-3,
// 1.42e-2, 0.165, 0.190, 0.972); the planar blast (planar_blast_test.cpp) at t = 0.5 0.0601 ->
// 0.0537 (coarse FVM 0.0735); the post-shock state at the outflow end of hybrid Sod
// (particle_2d_test.cpp) 4.2 / 2.9 / 2.9 % -> 3.9 / 5.5 / 5.2 % off in density / pressure /
// velocity (worse: mass taken from the dense side of the contact takes its energy, and the
// contact's pressure moves; keeping each cell's pressure instead gave 1.5 / 2.1 / 5.1 % there
// but 0.054 on the planar blast and 1.12 on Toro 5). Carrying each cell's own gas both ways:
// Toro 5 0.828, but the planar blast 0.072.
//
// Separate budgets do not keep a cell physical: a cell can take much of the momentum budget
// and little of the mass (in the hybrid LeBlanc tube, a cell at the shock held 0.0012 of SPH
// mass for the FVM's 0.0126, took 0.0023, and was given a velocity of 1.66, above both
// states', and a negative pressure). Where a cell would end below the bound below, the step's
// budget is matched instead by mixing each cell's whole SPH and FVM states
// (budget_mixing.hpp), which keeps every cell physical; the steps are counted ("hybrid steps
// whose budget mixed whole states"; in the tests only the LeBlanc tube's two such steps, one
// along x and one along y). The mixture is not the rule because it moves more cells, and
// whole states, towards the coarse grid. Measured as the rule: Toro's tests 1-5 L1 1.09e-2,
// 2.77e-2, 0.108, 0.139, 1.06 (1.13e-2, 1.85e-2, 0.128, 0.152, 0.974 with each cell's own
// gas carried first); and hybrid Sod and the planar blast failed their tests' bounds.
void HybridSimulation::match_fvm_budget(const std::vector<Conserved>& fvm_state,
                                        const std::vector<Conserved>& sph_state,
                                        std::vector<Conserved>& updated) {
  // A reflecting side is a mirror: the gas beyond it is this gas mirrored, its momentum normal
  // to the side the opposite, so the budget of the mirror-extended domain for that component
  // is zero and nothing is given back. Corrected on a quadrant's own cells, the x-momentum
  // budget (which the full domain's mirror quadrants cancel) pushed its gas away from the full
  // run's: 7.1e-3 after five steps of seed-blast with the conservative deposit; the full run
  // itself, mirror-symmetric, has a zero x-momentum budget to round-off.
  const hybrid::MatchedTotals matched = {true, !(sides_.reflect_x_low || sides_.reflect_x_high),
                                         !(sides_.reflect_y_low || sides_.reflect_y_high), true};
  // Gives back the budget of q, measured from the cells' values in `from`, into `updated`;
  // returns the largest share of a cell's difference given.
  auto give_back = [&](double Conserved::*q, const std::vector<Conserved>& from) {
    double missing = 0.0, excess = 0.0, deficit = 0.0;  // missing = FVM - SPH total
    for (std::size_t n = 0; n < fvm_state.size(); ++n) {
      const double difference = fvm_state[n].*q - from[n].*q;
      missing += difference;
      (difference > 0.0 ? deficit : excess) += std::abs(difference);
    }
    const double pool = missing > 0.0 ? deficit : excess;
    if (missing == 0.0 || !(pool > 0.0)) return 0.0;
    const double share = missing / pool;  // |share| <= 1: no cell overshoots its FVM value
    for (std::size_t n = 0; n < fvm_state.size(); ++n) {
      const double difference = fvm_state[n].*q - from[n].*q;
      if ((missing > 0.0) == (difference > 0.0)) updated[n].*q += share * std::abs(difference);
    }
    return std::abs(share);
  };
  updated = sph_state;
  counters_.largest_mass_correction =
      std::max(counters_.largest_mass_correction, give_back(&Conserved::density, sph_state));
  // The cells' SPH states with their corrected masses: mass taken from a cell is its own gas
  // (its momentum and energy go in proportion), mass given to it is the FVM's gas (the FVM
  // state's momentum and energy per unit mass come with it; mixed with the cell's gas, its
  // kinetic energy of relative motion becomes heat, as when two parcels mix).
  std::vector<Conserved> carried = sph_state;
  for (std::size_t n = 0; n < fvm_state.size(); ++n) {
    const Conserved& s = sph_state[n];
    const Conserved& f = fvm_state[n];
    const double added = updated[n].density - s.density;
    if (added < 0.0) {
      const double kept = updated[n].density / s.density;
      carried[n] = {updated[n].density, kept * s.momentum_x, kept * s.momentum_y, kept * s.energy};
    } else if (added > 0.0) {
      const double per_mass = added / f.density;
      carried[n] = {updated[n].density, s.momentum_x + per_mass * f.momentum_x,
                    s.momentum_y + per_mass * f.momentum_y, s.energy + per_mass * f.energy};
    }
  }
  updated = carried;
  if (matched[1]) give_back(&Conserved::momentum_x, carried);
  if (matched[2]) give_back(&Conserved::momentum_y, carried);
  counters_.largest_energy_correction =
      std::max(counters_.largest_energy_correction, give_back(&Conserved::energy, carried));

  // The bound: each cell's specific internal energy at least half the smaller of its SPH and
  // FVM states' (a mixture keeps all of it; the separate budgets may take some). Half, so that
  // the mixture steps in where a cell would otherwise lose its pressure, not wherever the
  // separate budgets cost a cell a little internal energy: with the whole bound, the particle
  // stability tests (test_stability_particles) mixed in 2092 steps and two of them failed
  // their bounds; with half, in 2 steps (the LeBlanc tube's, one along x and one along y,
  // whose separate budgets left a negative pressure), as with positivity alone.
  const auto specific_internal = [](const Conserved& c) {
    return (c.energy -
            0.5 * (c.momentum_x * c.momentum_x + c.momentum_y * c.momentum_y) / c.density) /
           c.density;
  };
  for (std::size_t n = 0; n < fvm_state.size(); ++n) {
    const double bound =
        0.5 * std::min(specific_internal(sph_state[n]), specific_internal(fvm_state[n]));
    if (!(updated[n].density > 0.0) || !(specific_internal(updated[n]) >= bound)) {
      ++counters_.mixed_budget_steps;
      bool converged = true;
      updated = hybrid::mix_to_fvm_budget(sph_state, fvm_state, matched, &converged);
      if (!converged) ++counters_.unconverged_mixtures;
      return;
    }
  }
}

// The same correction on the active particles, cell by cell (each particle takes its cell's
// change of mass, velocity and specific internal energy): without it SPH keeps its own totals,
// the grid is corrected again every step and the two drift apart (measured in hybrid Sod: the
// correction grew 0.03 % a step, to 4 % by t = 0.1).
void HybridSimulation::correct_active_particles(const std::vector<std::size_t>& cells,
                                                const std::vector<Conserved>& before,
                                                const std::vector<Conserved>& after) {
  const GridGeometry& g = fvm_.geometry();
  struct Change {
    double mass_factor = 1.0, shift_x = 0.0, shift_y = 0.0, energy_factor = 1.0;
  };
  std::vector<Change> change(static_cast<std::size_t>(g.nx) * g.ny);
  const auto internal = [](const Conserved& c) {
    return (c.energy -
            0.5 * (c.momentum_x * c.momentum_x + c.momentum_y * c.momentum_y) / c.density) /
           c.density;
  };
  for (std::size_t n = 0; n < cells.size(); ++n) {
    const int i = static_cast<int>(cells[n] % static_cast<std::size_t>(g.stride())) - g.ghost_cells;
    const int j = static_cast<int>(cells[n] / static_cast<std::size_t>(g.stride())) - g.ghost_cells;
    Change& c = change[static_cast<std::size_t>(j) * g.nx + i];
    const Conserved& b = before[n];
    const Conserved& a = after[n];
    c.mass_factor = a.density / b.density;
    c.shift_x = a.momentum_x / a.density - b.momentum_x / b.density;
    c.shift_y = a.momentum_y / a.density - b.momentum_y / b.density;
    const double e_before = internal(b), e_after = internal(a);
    if (e_before > 0.0 && e_after > 0.0) c.energy_factor = e_after / e_before;
  }
  sph::ParticleArrays& p = sph_->edit_particles();
  for (std::size_t n = 0; n < p.size(); ++n) {
    if (p.region[n] == kBoundary) continue;
    const long cell = hybrid::containing_cell(g, p.x[n], p.y[n]);
    if (cell < 0) continue;
    const Change& c = change[static_cast<std::size_t>(cell)];
    p.mass[n] *= c.mass_factor;
    p.vx[n] += c.shift_x;
    p.vy[n] += c.shift_y;
    p.energy[n] *= c.energy_factor;
  }
  // This closes the last sub-step too (sub_cycle() leaves it at AfterStep::walls_only): h,
  // lists, densities and pressures at the particles' positions and corrected masses.
  sph_->refresh();
}

}  // namespace blast
