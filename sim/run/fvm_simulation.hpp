// The stand-alone finite-volume method as a Simulation (paper section 3.1: "FVM only"), on the
// scene's simulated domain (the quadrant with quadrant symmetry), optionally growing from a small
// square around the blast when the shock nears an edge (paper sec. 5.1, domain/domain_growth.hpp).
#pragma once

#include <memory>
#include <optional>

#include "domain/domain_growth.hpp"
#include "fvm/ctu_solver.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

namespace blast {

class FvmSimulation final : public Simulation {
 public:
  /// Builds the grid and the solver from the scene and sets the initial state.
  explicit FvmSimulation(const Scene& scene);

  [[nodiscard]] std::string method_name() const override { return "fvm"; }
  [[nodiscard]] const IdealGas& gas() const override { return solver_->gas(); }
  [[nodiscard]] double stable_time_step() override;
  /// Advances and refills the ghost cells from the new interior, so that observers (frames,
  /// states) see the state the next step starts from, and a replay sees the same. With a
  /// growing domain, then enlarges the grid while a disturbance is near an edge.
  void advance(double dt) override;
  [[nodiscard]] std::optional<std::string> health_problem() const override;
  [[nodiscard]] Totals totals() const override;
  [[nodiscard]] std::optional<GridView> grid() const override;
  [[nodiscard]] std::vector<PlanItem> plan() const override;
  [[nodiscard]] std::vector<std::pair<std::string, double>> counters() const override;
  /// One line per growth of the domain.
  [[nodiscard]] const std::vector<std::string>& events() const override { return events_; }
  /// Takes the snapshot's interior cells; the grid (extent, cells) and gamma must be the
  /// scene's (with a growing domain: one of its windows). Ghost cells and primitives are
  /// recomputed from them, as every step does.
  void restore(const StateSnapshot& snapshot) override;

  [[nodiscard]] CtuSolver& solver() { return *solver_; }
  [[nodiscard]] const CtuSolver& solver() const { return *solver_; }
  /// The growing domain, when the scene asks for one.
  [[nodiscard]] const std::optional<DomainGrowth>& growth() const { return growth_; }

 private:
  /// While a disturbed cell is within margin_cells of a side that can move: the next window.
  void grow_while_near_edge();

  std::unique_ptr<CtuSolver> solver_;  ///< replaced by a larger one when the domain grows
  BoundarySet boundaries_;             ///< to refill the ghost cells after a step (see advance)
  std::optional<DomainGrowth> growth_;
  DomainGrowthParams growth_params_;
  Conserved ambient_;                  ///< the ambient gas: new cells, and "disturbed" is off it
  FvmFallbackCounts earlier_fallbacks_;  ///< of the solvers of smaller windows
  double time_ = 0.0;                  ///< for the events' text
  long steps_ = 0;
  std::vector<std::string> events_;
};

/// Grid totals of the interior cells, times the cell area.
[[nodiscard]] Totals grid_totals(const GridGeometry& geometry, const ConservedFields& fields);

/// A saved grid's conserved fields (ghost-free, row-major) into the interior cells of `fields`
/// (a restart); throws when a field is incomplete. The caller checks the geometry.
void copy_saved_grid(const StateSnapshot::Grid& saved, const GridGeometry& geometry,
                     ConservedFields& fields);

}  // namespace blast
