// The conservative deposit's fallback budget match (step 7 of HybridSimulation, conservative
// mode; HybridSimulation::match_fvm_budget calls it for a step whose separate budgets would
// leave a cell with too little internal energy): the particles' deposit gives each SPH-active
// cell a state S_n, the FVM step gave it F_n; the region's totals of mass, momentum and energy
// must be the FVM's (its fluxes through the region's edge are the conservation law's word), the
// shape inside SPH's. Each cell ends as the mixture
//     U_n = S_n + lambda_n (F_n - S_n),  0 <= lambda_n <= 1,
// with the weights the smallest (least squares, sum lambda_n^2) that make every constrained
// total of U equal to that of F. Why a mixture of whole states:
//   - the physical states (rho > 0, E - |m|^2 / (2 rho) > 0) form a convex set, so a mixture of
//     two physical states is physical: no density, pressure or internal energy can go negative,
//     whatever the budgets (given back one quantity at a time, with weights of its own, a cell
//     of the hybrid LeBlanc tube at the shock took little of the FVM's mass and much of its
//     momentum and was left with a negative pressure);
//   - mass, momentum and energy move together: the mass a cell gains or loses has a velocity
//     and a specific energy between the two states'. (Given back separately, the x-momentum
//     budget of Toro's test 2, whose gas leaves both ends at -2 and +2, cancelled between the
//     two halves while their masses were corrected: the particles of cells that had taken too
//     much mass from the boundary layer were sped up by 0.29 and lost 59 % of their internal
//     energy.)
//   - a cell whose two states agree is left alone (its difference is zero, so is its weight),
//     and lambda_n = 1 for all is always a solution (the FVM's own states), so one exists.
// The weights are lambda_n = clamp(d_n . mu, 0, 1) for d_n = F_n - S_n (the optimality
// conditions of the least-squares problem with box bounds); the multipliers mu (one per
// constrained total) are found by Newton's method on the convex dual, sum_n lambda_n d_n = M,
// M = sum_n d_n, each step a small linear solve.
#pragma once

#include <array>
#include <vector>

#include "eos/ideal_gas.hpp"

namespace blast::hybrid {

/// Which totals are matched: mass, x- and y-momentum, energy. (A reflecting side's normal
/// momentum is not: the mirror-extended domain's budget of it is zero, see match_fvm_budget.)
using MatchedTotals = std::array<bool, 4>;

/// The weights lambda_n in [0, 1] for the cells' SPH and FVM states (same length). If the
/// Newton solve does not converge (`converged` tells), the weights are 1 wherever the states
/// differ: the FVM's own states, a solution that always exists.
[[nodiscard]] std::vector<double> budget_mixing_weights(const std::vector<Conserved>& sph,
                                                        const std::vector<Conserved>& fvm,
                                                        MatchedTotals matched,
                                                        bool* converged = nullptr);

/// The mixtures U_n = S_n + lambda_n (F_n - S_n) with those weights, their totals then made
/// the FVM's to round-off: the Newton solve leaves them up to 1e-10 of the differences off, and
/// that rest goes to the cells strictly inside their bounds, in proportion to their differences
/// (a change of that relative size, which no cell's physicality notices).
[[nodiscard]] std::vector<Conserved> mix_to_fvm_budget(const std::vector<Conserved>& sph,
                                                       const std::vector<Conserved>& fvm,
                                                       MatchedTotals matched,
                                                       bool* converged = nullptr);

}  // namespace blast::hybrid
