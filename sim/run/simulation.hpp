// What the run loop drives: one method (FVM now; SPH and the hybrid later) behind one interface,
// and the read-only view that observers get of it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "eos/ideal_gas.hpp"
#include "fvm/grid.hpp"

namespace blast {

/// Integrals over the domain (cells and particles): mass, momentum, total energy.
struct Totals {
  double mass = 0.0;
  double momentum_x = 0.0;
  double momentum_y = 0.0;
  double energy = 0.0;
};

/// The grid part of the state, for observers. Fields include ghost cells (see grid.hpp).
struct GridView {
  const GridGeometry* geometry = nullptr;
  const ConservedFields* conserved = nullptr;
};

/// One line of the plan printed by `blast run --plan`.
struct PlanItem {
  std::string what;
  std::string detail;
};

class Simulation {
 public:
  virtual ~Simulation() = default;
  [[nodiscard]] virtual std::string method_name() const = 0;
  [[nodiscard]] virtual const IdealGas& gas() const = 0;
  /// The largest stable step from the method's own limit (CFL), before the run's time controls.
  [[nodiscard]] virtual double stable_time_step() = 0;
  /// Advances the state by dt.
  virtual void advance(double dt) = 0;
  /// Empty when the state is physical; else what is wrong and where (cell or particle).
  [[nodiscard]] virtual std::optional<std::string> health_problem() const = 0;
  [[nodiscard]] virtual Totals totals() const = 0;
  /// The grid, when the method has one.
  [[nodiscard]] virtual std::optional<GridView> grid() const = 0;
  /// Modules, sizes and memory, for --plan.
  [[nodiscard]] virtual std::vector<PlanItem> plan() const = 0;
  /// Method-specific counters for the log (e.g. positivity fallbacks), as "name value" lines.
  [[nodiscard]] virtual std::vector<std::pair<std::string, double>> counters() const = 0;
};

}  // namespace blast
