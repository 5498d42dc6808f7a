// The stand-alone finite-volume method as a Simulation (paper section 3.1: "FVM only").
#pragma once

#include <memory>

#include "fvm/ctu_solver.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

namespace blast {

class FvmSimulation final : public Simulation {
 public:
  /// Builds the grid and the solver from the scene and sets the initial state.
  explicit FvmSimulation(const Scene& scene);

  [[nodiscard]] std::string method_name() const override { return "fvm"; }
  [[nodiscard]] const IdealGas& gas() const override { return solver_.gas(); }
  [[nodiscard]] double stable_time_step() override;
  /// Advances and refills the ghost cells from the new interior, so that observers (frames,
  /// states) see the state the next step starts from, and a replay sees the same.
  void advance(double dt) override;
  [[nodiscard]] std::optional<std::string> health_problem() const override;
  [[nodiscard]] Totals totals() const override;
  [[nodiscard]] std::optional<GridView> grid() const override;
  [[nodiscard]] std::vector<PlanItem> plan() const override;
  [[nodiscard]] std::vector<std::pair<std::string, double>> counters() const override;
  /// Takes the snapshot's interior cells; the grid (extent, cells) and gamma must be the
  /// scene's. Ghost cells and primitives are recomputed from them, as every step does.
  void restore(const StateSnapshot& snapshot) override;

  [[nodiscard]] CtuSolver& solver() { return solver_; }
  [[nodiscard]] const CtuSolver& solver() const { return solver_; }

 private:
  CtuSolver solver_;
  BoundarySet boundaries_;  ///< to refill the ghost cells after a step (see advance)
};

/// Grid totals of the interior cells, times the cell area.
[[nodiscard]] Totals grid_totals(const GridGeometry& geometry, const ConservedFields& fields);

}  // namespace blast
