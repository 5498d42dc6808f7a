// The hybrid FVM-SPH method (Myers et al. 2024, sec. 4, Figs. 1-4): a coarse FVM grid carries
// the gas; Godunov SPH particles live only where gradients are steep, and the two exchange
// values every FVM step. One step of length dt_F (numbers as in the paper's Fig. 1):
//   1. the FVM advances dt_F over the whole grid;
//   2. cells whose gradients exceed the thresholds are flagged (flagging.hpp);
//   3. flagged cells grown by active_width are SPH-active, the next boundary_width cells SPH
//      boundary (coupling_regions.hpp; with the holds, hybrid_regions.cpp);
//   4. cells that just entered the SPH region get beta x beta particles on the lattice
//      (injection_map.hpp); particles in FVM-only cells are removed; the others keep their
//      places, active in active cells, boundary particles in boundary cells;
//   5. the boundary particles take the FVM state at their positions by bilinear interpolation
//      (Eq. 23) and are frozen (they drift with their velocity, see update_particles());
//   6. SPH sub-cycles with its own CFL step until it reaches the FVM time (last step clipped);
//   7. the particles give their state back to the SPH-active cells (Eq. 24, or conservatively;
//      hybrid_deposit.cpp);
//   8. the cells' conserved variables are the new state; ghost cells are refilled next step.
// The FVM grid is the state of record: totals() are the grid's.
#pragma once

#include <memory>
#include <optional>

#include "fvm/ctu_solver.hpp"
#include "hybrid/flagging.hpp"
#include "hybrid/grid_transfer.hpp"
#include "run/phase_timers.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"
#include "sph/gsph_solver.hpp"

namespace blast {

struct HybridCounters {
  long injected = 0;   ///< particles injected in all
  long removed = 0;    ///< active particles removed in all (left the SPH region)
  long inflow = 0;     ///< boundary particles that became active (drifted in, or their cell did)
  long sub_steps = 0;  ///< SPH steps in all
  long fvm_steps = 0;
  std::size_t peak_particles = 0;
  /// Conservative deposit: the largest net SPH-FVM difference of the active region's mass and
  /// energy relative to the sum of the cells' differences (1 = all one way; near 0 = the cells
  /// disagree both ways but the totals agree).
  double largest_mass_correction = 0.0;
  double largest_energy_correction = 0.0;
  /// Conservative deposit: steps whose budget mixed whole SPH and FVM states (budget_mixing.hpp)
  /// because the separate budgets would have left a cell with too little internal energy.
  long mixed_budget_steps = 0;
  long unconverged_mixtures = 0;  ///< of those, solves that took the FVM's own states
  /// Cells that entered the SPH region within kQuickReentrySteps FVM steps of leaving it: the
  /// region flickers where the flag criteria sit at the noise of the deposited cells, and each
  /// such cell is laid anew on the lattice next to particles that stayed, whose spacing the
  /// flow has changed (a disturbance; see update_particles()).
  long quick_reentries = 0;
  /// Cells kept in the SPH region as boundary cells when they would have left it, summed over
  /// the FVM steps ([hybrid] hold_fraction; HybridSimulation::hold_leaving_cells).
  long held_cells = 0;
};

/// FVM steps within which a cell that left the SPH region and enters it again counts as a quick
/// re-entry (HybridCounters::quick_reentries).
inline constexpr long kQuickReentrySteps = 4;

class HybridSimulation final : public Simulation {
 public:
  explicit HybridSimulation(const Scene& scene);
  ~HybridSimulation() override;

  [[nodiscard]] std::string method_name() const override { return "hybrid"; }
  [[nodiscard]] const IdealGas& gas() const override { return fvm_.gas(); }
  /// The FVM's CFL step (the coarse grid sets the pace; SPH sub-cycles inside it).
  [[nodiscard]] double stable_time_step() override;
  void advance(double dt) override;
  [[nodiscard]] std::optional<std::string> health_problem() const override;
  [[nodiscard]] Totals totals() const override;
  [[nodiscard]] std::optional<GridView> grid() const override;
  [[nodiscard]] std::optional<ParticleView> particles() const override;
  [[nodiscard]] std::vector<PlanItem> plan() const override;
  [[nodiscard]] std::vector<std::pair<std::string, double>> counters() const override;
  [[nodiscard]] std::vector<std::pair<std::string, double>> step_phases() const override;
  /// A restart from a saved state (grid, cell regions, particles); the counters start afresh.
  void restore(const StateSnapshot& snapshot) override;

  [[nodiscard]] const CtuSolver& fvm() const { return fvm_; }
  [[nodiscard]] const std::vector<std::int8_t>& cell_regions() const { return region_; }
  [[nodiscard]] std::size_t particle_count() const;
  [[nodiscard]] const sph::ParticleArrays* particle_arrays() const;
  [[nodiscard]] const HybridCounters& hybrid_counters() const { return counters_; }
  [[nodiscard]] double particle_spacing() const { return spacing_; }

 private:
  [[nodiscard]] std::vector<std::int8_t> regions_for(const hybrid::FlagCriteria& criteria) const;
  /// The regions of the FVM state now, with the holds; `held` (if given) takes the number of
  /// cells hold_leaving_cells kept.
  [[nodiscard]] std::vector<std::int8_t> current_regions(long* held = nullptr) const;
  [[nodiscard]] bool streams_in(int i, int j, int side) const;
  void hold_inflow_sides(std::vector<std::int8_t>& region) const;
  /// Returns the number of cells it kept in the SPH region.
  long hold_leaving_cells(std::vector<std::int8_t>& region) const;
  void update_particles(const std::vector<std::int8_t>& new_region);
  void lay_outflow_ring(const std::vector<std::int8_t>& new_region, sph::ParticleArrays& p);
  void sub_cycle(double dt);
  void deposit(const std::vector<std::int8_t>& region);
  void match_fvm_budget(const std::vector<Conserved>& fvm_state,
                        const std::vector<Conserved>& sph_state, std::vector<Conserved>& updated);
  void correct_active_particles(const std::vector<std::size_t>& cells,
                                const std::vector<Conserved>& before,
                                const std::vector<Conserved>& after);

  Scene scene_;
  CtuSolver fvm_;
  HybridParams params_;
  hybrid::FlagCriteria criteria_;
  double spacing_;
  hybrid::GridSides sides_;               ///< for the deposit and the regions' neighbourhoods
  std::vector<std::int8_t> region_;       ///< CellRegion per interior cell, [ny][nx]
  /// Per interior cell, the FVM step (counters_.fvm_steps) at which it last left the SPH region,
  /// -1 if it has not; for the quick re-entry counter only (not saved: after a restart the
  /// counter starts afresh, as every counter).
  std::vector<long> left_at_;
  std::unique_ptr<sph::GsphSolver> sph_;  ///< absent until the first particle exists
  std::int64_t next_id_ = 0;
  std::size_t initial_particles_ = 0;  ///< laid by the constructor, for the plan
  HybridCounters counters_;
  /// Seconds inside advance() by step of the algorithm (the numbers of advance()'s comments).
  PhaseTimers step_times_;
  std::string sub_cycle_problem_;
};

}  // namespace blast
