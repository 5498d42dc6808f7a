// What the run loop drives: one method (FVM now; SPH and the hybrid later) behind one interface,
// and the read-only view that observers get of it.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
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

/// Region tags of cells and particles (the state layout in ../shared/DESIGN.md).
enum class CellRegion : std::int8_t { fvm_only = 0, sph_boundary = 1, sph_active = 2 };
enum class ParticleRegion : std::int8_t { boundary = 1, active = 2, injected = 3 };

/// The grid part of the state, for observers. Fields include ghost cells (see grid.hpp).
struct GridView {
  const GridGeometry* geometry = nullptr;
  const ConservedFields* conserved = nullptr;
  /// Per-cell CellRegion, interior cells only, row-major [ny][nx]; null without a hybrid.
  const std::vector<std::int8_t>* region = nullptr;
};

/// The particle part of the state, for observers: struct-of-arrays pointers, `count` each.
/// `region` holds ParticleRegion values.
struct ParticleView {
  std::size_t count = 0;
  const std::int64_t* id = nullptr;
  const double* position_x = nullptr;
  const double* position_y = nullptr;
  const double* velocity_x = nullptr;
  const double* velocity_y = nullptr;
  const double* density = nullptr;
  const double* pressure = nullptr;
  const double* internal_energy = nullptr;  ///< specific internal energy e
  const double* mass = nullptr;
  const double* smoothing_length = nullptr;
  const std::int8_t* region = nullptr;
  /// The id the next particle laid will get, where the method lays particles as it runs (the
  /// hybrid); -1 where it does not. Saved so that a resumed run numbers them as the
  /// uninterrupted one: the newest particles may be gone by then, so the largest id saved
  /// does not tell.
  std::int64_t next_id = -1;
};

/// A saved state as a method gets it back for a restart (sim/io reads it from a state file):
/// the grid's interior cells only, row-major with y slowest ([ny][nx]), and the particles as
/// arrays of equal length. Absent parts are absent, as in the file.
struct StateSnapshot {
  double time = 0.0;
  long step = 0;
  double dt = 0.0;                            ///< the last step taken
  std::optional<double> growth_reference_dt;  ///< TimeControl::growth_reference_dt
  double gamma = 1.4;
  struct Grid {
    int nx = 0, ny = 0;
    double x_min = 0.0, y_min = 0.0, dx = 0.0, dy = 0.0;
    std::vector<double> density, momentum_x, momentum_y, energy;
    std::vector<std::int8_t> region;  ///< CellRegion per cell; empty when not saved
  };
  struct Particles {
    std::vector<std::int64_t> id;
    std::vector<double> position_x, position_y, velocity_x, velocity_y, density, pressure,
        internal_energy, mass, smoothing_length;
    std::vector<std::int8_t> region;  ///< ParticleRegion
    std::optional<std::int64_t> next_id;  ///< ParticleView::next_id, where saved
  };
  std::optional<Grid> grid;
  std::optional<Particles> particles;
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
  /// The run loop's phase for advance() ("hybrid step"), which step_phases() breaks down.
  [[nodiscard]] std::string step_phase_name() const { return method_name() + " step"; }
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
  /// The particles, when the method has them.
  [[nodiscard]] virtual std::optional<ParticleView> particles() const { return std::nullopt; }
  /// Modules, sizes and memory, for --plan.
  [[nodiscard]] virtual std::vector<PlanItem> plan() const = 0;
  /// Method-specific counters for the log (e.g. positivity fallbacks), as "name value" lines.
  [[nodiscard]] virtual std::vector<std::pair<std::string, double>> counters() const = 0;
  /// Where the time inside advance() went, in seconds by part, for the log ("fvm step",
  /// "sph: forces", ...): the breakdown of the run loop's "<method> step" phase. Empty when
  /// the method keeps none.
  [[nodiscard]] virtual std::vector<std::pair<std::string, double>> step_phases() const {
    return {};
  }
  /// What happened to the method's set-up since the run began (e.g. "domain grown to ..."), one
  /// line each, oldest first; the run log writes them.
  [[nodiscard]] virtual const std::vector<std::string>& events() const {
    static const std::vector<std::string> none;
    return none;
  }
  /// Replaces the state by a saved one (restart), so that the next steps are the ones the saved
  /// run would have taken. Throws std::runtime_error when the snapshot does not fit the method.
  virtual void restore(const StateSnapshot&) {
    throw std::runtime_error("restart is not supported for method " + method_name());
  }
};

}  // namespace blast
