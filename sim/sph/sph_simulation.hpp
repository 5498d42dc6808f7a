// The stand-alone particle method as a Simulation (the paper's "SPH" runs, sec. 3.2): a GSPH
// solver on the scene's initial lattice, with the scene's boundaries.
#pragma once

#include "run/simulation.hpp"
#include "scene/scene.hpp"
#include "sph/gsph_solver.hpp"

namespace blast {

class SphSimulation final : public Simulation {
 public:
  /// Lays the lattice (sph/lattice.hpp) and computes h, rho, p, c on it.
  explicit SphSimulation(const Scene& scene);

  [[nodiscard]] std::string method_name() const override { return "sph"; }
  [[nodiscard]] const IdealGas& gas() const override { return solver_.gas(); }
  /// cfl min(h / c) over the active particles.
  [[nodiscard]] double stable_time_step() override { return solver_.stable_time_step(); }
  void advance(double dt) override { solver_.advance(dt); }
  /// The first real particle with a NaN, or a non-positive density, pressure or energy.
  [[nodiscard]] std::optional<std::string> health_problem() const override;
  /// Mass, momentum and total energy m (e + |v|^2 / 2) of the active particles (the frozen
  /// boundary layers outside the domain are not part of the gas being simulated).
  [[nodiscard]] Totals totals() const override;
  [[nodiscard]] std::optional<GridView> grid() const override { return std::nullopt; }
  /// The real particles (active and frozen boundary), ghosts excluded.
  [[nodiscard]] std::optional<ParticleView> particles() const override;
  [[nodiscard]] std::vector<PlanItem> plan() const override;
  [[nodiscard]] std::vector<std::pair<std::string, double>> counters() const override;
  /// The saved particles replace the lattice's (restart): ids, positions, velocities, masses,
  /// energies, regions, smoothing lengths, and the densities and pressures that frozen particles
  /// hold, in the saved order. Throws when the state has a grid, no particles, or another gamma.
  void restore(const StateSnapshot& snapshot) override;

  [[nodiscard]] sph::GsphSolver& solver() { return solver_; }
  [[nodiscard]] const sph::GsphSolver& solver() const { return solver_; }

 private:
  double spacing_;
  sph::GsphSolver solver_;
};

/// The SPH solver's box: the scene's domain and boundary kinds.
[[nodiscard]] sph::Box sph_box(const Scene& scene);

}  // namespace blast
