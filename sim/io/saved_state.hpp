// A state read from a file, seen through the same read-only interface as a running simulation
// (grid and particle views, totals, gas), so that observers such as the renderer can draw a
// saved state exactly as they drew the live one (`blast replay`). It cannot step.
#pragma once

#include "io/state_file.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

namespace blast {

class SavedState final : public Simulation {
 public:
  /// Lays the grid out with `ghost_cells` ghost layers, filled from the interior by the
  /// scene's boundary conditions (as the solver fills them before each step).
  SavedState(LoadedState state, const Domain& domain, int ghost_cells);

  [[nodiscard]] std::string method_name() const override;
  [[nodiscard]] const IdealGas& gas() const override { return gas_; }
  /// Throws std::logic_error: a saved state cannot step.
  [[nodiscard]] double stable_time_step() override;
  void advance(double dt) override;
  [[nodiscard]] std::optional<std::string> health_problem() const override { return {}; }
  [[nodiscard]] Totals totals() const override;
  [[nodiscard]] std::optional<GridView> grid() const override;
  [[nodiscard]] std::optional<ParticleView> particles() const override;
  [[nodiscard]] std::vector<PlanItem> plan() const override { return {}; }
  [[nodiscard]] std::vector<std::pair<std::string, double>> counters() const override { return {}; }

  [[nodiscard]] const LoadedState& state() const { return state_; }
  [[nodiscard]] double time() const { return state_.snapshot.time; }
  [[nodiscard]] long step() const { return state_.snapshot.step; }

 private:
  LoadedState state_;
  IdealGas gas_;
  GridGeometry geometry_;
  ConservedFields conserved_;
};

}  // namespace blast
