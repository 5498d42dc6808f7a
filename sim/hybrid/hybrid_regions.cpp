// Steps 2-3 of HybridSimulation (hybrid_simulation.hpp): the cell regions of each FVM step, from
// the flags grown into active and boundary rings, with the holds on top: cells leaving the SPH
// region ([hybrid] hold_fraction) and the sides the gas streams in through.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "hybrid/coupling_regions.hpp"
#include "hybrid/hybrid_simulation.hpp"  // the class; this file defines its steps 2-3
#include "hybrid/region_codes.hpp"

namespace blast {

using namespace hybrid_codes;

// Steps 2-3 with the given flag criteria: the flagged cells of the FVM state grown into the
// active and boundary rings.
std::vector<std::int8_t> HybridSimulation::regions_for(const hybrid::FlagCriteria& criteria) const {
  const GridGeometry& g = fvm_.geometry();
  return hybrid::coupling_regions(hybrid::flag_cells(g, fvm_.primitives(), criteria), g.nx, g.ny,
                                  params_.active_width, params_.boundary_width, params_.gap_fill,
                                  sides_);
}

std::vector<std::int8_t> HybridSimulation::current_regions(long* held) const {
  std::vector<std::int8_t> region = regions_for(criteria_);
  const long held_now = hold_leaving_cells(region);
  if (held) *held = held_now;
  hold_inflow_sides(region);
  return region;
}

// [hybrid] hold_fraction: a cell that was in the SPH region and would leave it stays a boundary
// cell while the regions of the lowered thresholds (flags at hold_fraction x the thresholds,
// grown as the real ones) still hold it and it lies in a gap of the active set (below). Its
// particles stay, frozen and drifting with the FVM's gas as every boundary particle, and become
// active again in place if the cell does. Without it a cell whose flags sit at a threshold (the
// deposited cells' values fluctuate there) leaves the region, loses its particles and is laid
// anew on the lattice a step or two later, next to particles whose spacing the flow has
// changed, and every such junction sends out a disturbance. It depends only on the saved cell
// regions and the FVM state, so restarts keep it.
//
// Only in the gaps of the active set: the cells that the closing of the active cells by
// 2 (active_width + boundary_width) cells adds (coupling_regions' gap fill with that width),
// i.e. with active cells on both sides, not the cells a band leaves behind it. Held behind a
// moving band, the held cells' particles drift into its trailing boundary ring, which then no
// longer empties and is not laid anew from the FVM state, and the blasts' shocks fell behind:
// the planar blast (planar_blast_test.cpp) 0.25 coarse cells behind the reference, L1 0.059
// for 0.054 without the hold; dropping those particles where they left a held cell for a ring
// cell gave 0.054 back but lost what the hold gains elsewhere (LeBlanc 1.67e-2, Toro 5 1.33).
// Holding every leaving cell within 2 (active_width + boundary_width) cells of an active one
// (the rule before this one; some such limit is needed, as a weak pulse whose gradients stay
// between the lowered and the real thresholds otherwise keeps its whole band of frozen
// particles after its last active cell has gone: 4,992 at the end of the resume tests' pulse
// instead of none) gave the same open end, LeBlanc 7.4e-3 but Toro 5 1.007, configuration 3
// 7.8e-3, the planar blast 0.059 and the 1 kt quadrant -0.86 / -1.63 %. A cell with active
// cells within 16 cells on both sides along its row or column instead of the square closing:
// the same in the tubes, but in the 1 kt quadrant 2,242 quick re-entries and 62,247 particles
// at most.
//
// Measured with 0.5 (the default) against 0 (24 Dec 2026): Sod's shock out through an open end
// (particle_2d_test.cpp) leaves the post-shock state in x > 0.9 0.85 / 1.14 / 1.90 % off in
// density / pressure / velocity instead of 3.9 / 5.5 / 5.2 %, with 36 quick re-entries instead
// of 176; LeBlanc's L1 1.39e-2 (1.66e-2); configuration 3's diagonal asymmetry 1.8e-3 (4.2e-3);
// Toro 1-5 9.04e-3, 2.64e-2, 9.65e-2, 0.112, 0.924 (the same); the planar blast 0.0545
// (0.0539; coarse FVM 0.073), its shock 0.20 coarse cells ahead of the reference's (0.11); the
// 1 kt quadrant (`blast compare blast-1kt-quadrant` with `--set hybrid:hybrid.hold_fraction=0.5`):
// 616 quick re-entries instead of 1,545, 17,472 particles laid instead of 37,936 and 11,362
// removed instead of 41,043, 50,014 at most (50,297), shock radius at 631 / 1000 us -0.70 / -1.46 %
// (-0.38 / -1.11 %), peak density -15.3 / -6.3 % (-16.75 / -5.3 %). Thresholds of 0.098 and 0.102
// instead of the scene's 0.1, without the hold, give -0.65 / -1.39 % and -0.36 / -0.90 %: the
// radius with the hold lies just beyond that scatter; on the 10 kt quadrant (`blast compare
// blast-10kt-quadrant`, the same override) the radius at 100 / 225 / 631 / 1000 us is -1.25 /
// -0.58 / -0.65 / -0.47 % with the hold against -1.18 / -0.92 / -0.71 / -0.64 %, the peak
// density at 1 ms -10.5 % against -14.2 %, 215,280 particles at most against 208,100. Mixed,
// so the blast scenes keep hold_fraction = 0 (their figures as measured before the hold).
// Other fractions on the Sod case, with the first rule: 0.6 0.82 / 1.10 / 1.83 %, 0.4 0.85 /
// 1.15 / 1.90 %, 0.8 1.4 / 1.9 / 2.7 % (32 particles left at the end), 0.9 2.5 / 3.4 / 5.1 %;
// holding only cells that were active, 1.6 / 2.2 / 3.0 %.
long HybridSimulation::hold_leaving_cells(std::vector<std::int8_t>& region) const {
  if (!(params_.hold_fraction > 0.0) || region_.size() != region.size()) return 0;
  const GridGeometry& g = fvm_.geometry();
  hybrid::FlagCriteria lowered = criteria_;
  for (double& threshold : lowered.threshold) threshold *= params_.hold_fraction;
  const std::vector<std::int8_t> held = regions_for(lowered);
  std::vector<std::uint8_t> active(region.size(), 0);
  for (std::size_t c = 0; c < region.size(); ++c) active[c] = region[c] == kCellActive ? 1 : 0;
  const int reach = 2 * (params_.active_width + params_.boundary_width);
  const std::vector<std::uint8_t> in_gap =
      hybrid::erode(hybrid::dilate(active, g.nx, g.ny, reach, sides_), g.nx, g.ny, reach, sides_);
  long count = 0;
  for (std::size_t c = 0; c < region.size(); ++c) {
    if (region[c] == kCellFvm && region_[c] != kCellFvm && held[c] != kCellFvm && in_gap[c]) {
      region[c] = static_cast<std::int8_t>(CellRegion::sph_boundary);
      ++count;
    }
  }
  return count;
}

// Whether the gas enters through open side `side` (Domain::boundary's order) at its interior
// edge cell (i, j), faster than Mach 0.05: quiet gas, which drifts either way by round-off and
// the summation bias of the particles, counts as resting.
bool HybridSimulation::streams_in(int i, int j, int side) const {
  const PrimitiveFields& q = fvm_.primitives();
  const std::size_t edge = fvm_.geometry().index(i, j);
  const double outward = side == 0   ? -q.velocity_x[edge]
                         : side == 1 ? q.velocity_x[edge]
                         : side == 2 ? -q.velocity_y[edge]
                                     : q.velocity_y[edge];
  return outward < -0.05 * fvm_.gas().sound_speed(q.density[edge], q.pressure[edge]);
}

// Where the gas streams in through an open side, the active particles stay boundary_width cells
// away from it: those cells are SPH boundary cells, whose frozen particles take the FVM state
// every step and drift in with the gas (joining the active ones when they reach an active
// cell; the cell is laid anew on the lattice once it has emptied below kRefillFraction of its
// FVM mass), so the FVM's inflow condition feeds the particle region. Active particles at
// the side itself have nothing upstream of them - no particle enters behind them, and the ring
// beyond the side is laid only where the gas leaves (lay_outflow_ring) - so the gas drained
// away from the side: in Toro's test 5 (inflow at Mach 1.9 at x = 1) the cells at the inflow end
// fell to density 1.1 instead of 5.99 and the tube's mass balance through its ends was 13 % off;
// with the side held, 6.0 and 2.9e-7. In Sod's tube with the rarefaction out through x = 0
// (t = 0.5, coarse cells 0.02) the end cell held 0.45 instead of the exact 0.651 and the tube's
// L1 density error was 6.3e-2; now 0.65 and 3.4e-2, but the cells just inside the held ones
// (0.04 < x < 0.12) are 10-19 % above the exact rarefaction: the upstream edge of the SPH
// region, not the side, and the coarse FVM alone is within 3 % there.
void HybridSimulation::hold_inflow_sides(std::vector<std::int8_t>& region) const {
  const GridGeometry& g = fvm_.geometry();
  const int depth = params_.boundary_width;
  const auto hold = [&](int i, int j) {
    std::int8_t& cell = region[static_cast<std::size_t>(j) * g.nx + i];
    if (cell == kCellActive) cell = static_cast<std::int8_t>(CellRegion::sph_boundary);
  };
  const int across_x = std::min(depth, g.nx), across_y = std::min(depth, g.ny);
  for (int j = 0; j < g.ny; ++j) {
    if (sides_.open(0) && streams_in(0, j, 0)) {
      for (int k = 0; k < across_x; ++k) hold(k, j);
    }
    if (sides_.open(1) && streams_in(g.nx - 1, j, 1)) {
      for (int k = 0; k < across_x; ++k) hold(g.nx - 1 - k, j);
    }
  }
  for (int i = 0; i < g.nx; ++i) {
    if (sides_.open(2) && streams_in(i, 0, 2)) {
      for (int k = 0; k < across_y; ++k) hold(i, k);
    }
    if (sides_.open(3) && streams_in(i, g.ny - 1, 3)) {
      for (int k = 0; k < across_y; ++k) hold(i, g.ny - 1 - k);
    }
  }
}

}  // namespace blast
