// The stand-alone particle method as a Simulation (the paper's "SPH" runs, sec. 3.2): a GSPH
// solver on the scene's initial lattice, with the scene's boundaries, on the simulated domain
// (the quadrant with quadrant symmetry), optionally growing from a small square around the blast
// (paper sec. 5.1, domain/domain_growth.hpp, sph/lattice_growth.hpp).
#pragma once

#include <memory>
#include <optional>

#include "domain/domain_growth.hpp"

#include "run/simulation.hpp"
#include "scene/scene.hpp"
#include "sph/gsph_solver.hpp"

namespace blast {

class SphSimulation final : public Simulation {
 public:
  /// Lays the lattice (sph/lattice.hpp) and computes h, rho, p, c on it.
  explicit SphSimulation(const Scene& scene);

  [[nodiscard]] std::string method_name() const override { return "sph"; }
  [[nodiscard]] const IdealGas& gas() const override { return solver_->gas(); }
  /// cfl min(h / c) over the active particles.
  [[nodiscard]] double stable_time_step() override { return solver_->stable_time_step(); }
  /// One GSPH step; with a growing domain, then enlarges the box while a particle within
  /// margin_cells spacings of a side that can move has been set in motion.
  void advance(double dt) override;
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
  [[nodiscard]] std::vector<std::pair<std::string, double>> step_phases() const override;
  /// One line per growth of the domain.
  [[nodiscard]] const std::vector<std::string>& events() const override { return events_; }
  /// The saved particles replace the lattice's (restart): ids, positions, velocities, masses,
  /// energies, regions, smoothing lengths, and the densities and pressures that frozen particles
  /// hold, in the saved order. Throws when the state has a grid, no particles, or another gamma.
  void restore(const StateSnapshot& snapshot) override;

  [[nodiscard]] sph::GsphSolver& solver() { return *solver_; }
  [[nodiscard]] const sph::GsphSolver& solver() const { return *solver_; }
  /// The box the particles live in now (the growing domain's window, else the simulated domain).
  [[nodiscard]] Domain current_box() const;

 private:
  void grow_while_near_edge();
  /// Whether the box is too narrow for the mirror ghosts of its reflecting walls.
  [[nodiscard]] bool narrower_than_mirror_ghosts() const;
  /// current_box() as the solver's walls.
  [[nodiscard]] sph::Box solver_box() const;

  Scene scene_;  ///< for laying new lattice rows when the domain grows
  double spacing_;
  std::optional<DomainGrowth> growth_;
  std::unique_ptr<sph::GsphSolver> solver_;
  double ambient_sound_speed_ = 0.0;
  double time_ = 0.0;
  long steps_ = 0;
  std::vector<std::string> events_;
};

/// The SPH solver's box: the scene's domain and boundary kinds.
[[nodiscard]] sph::Box sph_box(const Scene& scene);

namespace sph {
/// The first `count` (real) particles of `p` as the read-only view observers get.
[[nodiscard]] ParticleView particle_view(const ParticleArrays& p, std::size_t count);

/// The saved particles as particle arrays (ids, positions, velocities, masses, energies,
/// regions, h, density and pressure), in the saved order; throws when an array is incomplete.
[[nodiscard]] ParticleArrays particles_from_snapshot(const StateSnapshot::Particles& saved);
}  // namespace sph

}  // namespace blast
