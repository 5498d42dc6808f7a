// The stand-alone GSPH solver: particles, ghosts, neighbour search and one time step, as PySPH's
// GSPHScheme with its Euler integrator (the scheme of Myers et al. 2024, sec. 2.2 and 3.2).
//
// The state is kept consistent at the current positions: after construction and after every
// advance(), h, density, pressure and sound speed belong to the positions, velocities and
// energies of that moment (so observers never see a density one step old). One step:
//   1. gradients of rho, p, v and div v on the real particles; ghosts copy them (gradients.hpp);
//   2. GSPH accelerations and energy rates from every pair (gsph_forces.hpp, gsph_pair.hpp);
//   3. Euler update of the active particles (PySPH's GSPHStep), which conserves the total
//      energy exactly: v' = v + dt a/2, v <- v + dt a, e <- e + dt (dE/dt - v' . a),
//      x <- x + dt v';
//   4. walls: periodic wrap, reflection at reflecting walls, removal of active particles that
//      left through an outflow side; with [sph] outflow = "zero-gradient" (the default) it
//      joins the buffer beyond the side instead, which takes the state of the gas just inside
//      (outflow_buffer.hpp);
//   5. spatial sort of the real particles (cell order, for cache locality; ids stay with them);
//   6. ghosts; pilot number density n~ with 2h and h = eta n~^(-1/2) (the pilot density
//      rho~ = m n~); ghosts again, as wide as the new h needs; neighbour lists; summation
//      density; EOS (density.hpp). Everything from the second ghost layer on depends only on the
//      real particles' state and h, which is what a state file holds: restore() redoes that
//      part and a restarted run continues bit for bit.
// Frozen boundary particles hold position, velocity, density, pressure, energy and h; with
// set_coupled(true) (the hybrid's boundary layer) they move with their frozen velocity and only
// the coupling sets their state.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "eos/ideal_gas.hpp"
#include "sph/cell_list.hpp"
#include "sph/ghosts.hpp"
#include "sph/gsph_forces.hpp"
#include "sph/neighbour_list.hpp"
#include "sph/particles.hpp"
#include "sph/sph_params.hpp"

namespace blast::sph {

/// Wall-clock seconds spent in each part of the step, summed over the run.
struct StageTimes {
  double walls_and_sort = 0.0, ghosts = 0.0, smoothing_length = 0.0, neighbours = 0.0,
         density = 0.0, gradients = 0.0, forces = 0.0, update = 0.0;
  [[nodiscard]] double total() const {
    return walls_and_sort + ghosts + smoothing_length + neighbours + density + gradients + forces +
           update;
  }
  /// The stages as (prefix + name, seconds), in the order of the step, for the run log.
  [[nodiscard]] std::vector<std::pair<std::string, double>> named(const std::string& prefix) const {
    return {{prefix + "walls and sort", walls_and_sort},
            {prefix + "ghosts", ghosts},
            {prefix + "smoothing lengths (pilot density)", smoothing_length},
            {prefix + "neighbour lists", neighbours},
            {prefix + "summation density", density},
            {prefix + "gradients", gradients},
            {prefix + "forces (pairs, Riemann problems)", forces},
            {prefix + "update", update}};
  }
};

struct SolverCounters {
  long steps = 0;
  long pairs = 0;                     ///< pair evaluations in the force loop
  long reconstruction_fallbacks = 0;  ///< pairs whose reconstructed rho or p was reset
  long removed = 0;                   ///< active particles that left through an outflow side
};

/// What advance() leaves behind.
enum class AfterStep {
  /// The state consistent at the new positions: ghosts, h, neighbours, density, EOS (steps 4-6
  /// of the header).
  prepared,
  /// Only moved and walls applied (step 4): h, density, pressure, sound speed and the lists
  /// are those before the step. For a coupling that edits the particles next and refresh()es
  /// them anyway (the hybrid's conservative deposit): the closing step 5-6 it would throw away
  /// is not done. Only positions, velocities, masses and energies may be read before refresh().
  walls_only,
};

class GsphSolver {
 public:
  /// `particles` holds real particles only (active and frozen). Computes h, rho, p, c.
  GsphSolver(ParticleArrays particles, const Box& box, IdealGas gas, SphParams params);

  /// cfl min(h / c) over the active particles.
  [[nodiscard]] double stable_time_step() const;
  void advance(double dt, AfterStep after = AfterStep::prepared);

  [[nodiscard]] const ParticleArrays& particles() const { return particles_; }
  /// The real particles (ghosts dropped) for a coupling that injects, removes or resets them
  /// (the hybrid); call refresh() before the next stable_time_step() or advance().
  [[nodiscard]] ParticleArrays& edit_particles();
  /// After edit_particles() (or advance(dt, AfterStep::walls_only)): every array has the new
  /// particle count; recomputes ghosts, h, neighbours, density and the EOS at the current
  /// positions.
  void refresh();
  /// Moves the walls (a growing domain); call refresh() before the next step.
  void set_box(const Box& box) { box_ = box; }
  /// Replaces the real particles by saved ones (a restart): every state field and h as saved,
  /// in the saved order. Recomputes ghosts, neighbours, density and the EOS from them without
  /// moving, sorting or re-smoothing, exactly as the end of the step that produced them did,
  /// so that the next steps are bit for bit those of the saved run.
  void restore(ParticleArrays particles);
  /// Real particles: the first real_count() entries of particles() (ghosts follow).
  [[nodiscard]] std::size_t real_count() const { return real_; }
  [[nodiscard]] std::size_t ghost_count() const { return ghosts_.size(); }
  [[nodiscard]] const NeighbourList& neighbours() const { return neighbours_; }
  [[nodiscard]] const IdealGas& gas() const { return gas_; }
  [[nodiscard]] const SphParams& params() const { return params_; }
  [[nodiscard]] const Box& box() const { return box_; }
  [[nodiscard]] const SolverCounters& counters() const { return counters_; }
  [[nodiscard]] const StageTimes& stage_times() const { return times_; }
  [[nodiscard]] double kernel_support() const;
  /// The coupling (the hybrid) owns the frozen particles: they move with their own (frozen)
  /// velocity during steps, and the layers beyond outflow sides are the coupling's to lay (no
  /// zero-gradient refresh, sph/outflow_buffer.hpp). Off by default (stand-alone SPH).
  void set_coupled(bool coupled) { coupled_ = coupled; }

 private:
  template <class Kernel>
  void prepare();
  template <class Kernel>
  void update_neighbours_and_density();
  template <class Kernel>
  void step(double dt, AfterStep after);
  void apply_walls();
  void sort_spatially();
  void integrate(double dt);
  [[nodiscard]] double max_smoothing_length() const;
  /// Whether the frozen particles beyond outflow sides are a zero-gradient buffer.
  [[nodiscard]] bool outflow_buffers() const {
    return !coupled_ && params_.outflow == SphOutflow::zero_gradient;
  }
  [[nodiscard]] double min_smoothing_length() const;

  ParticleArrays particles_;
  std::size_t real_ = 0;
  Box box_;
  IdealGas gas_;
  SphParams params_;
  GhostLayer ghosts_;
  CellList cells_;
  CellList order_cells_;  ///< the spatial sort's (kept: its arrays are reused every step)
  PermuteScratch permute_scratch_;
  NeighbourList neighbours_;
  NeighbourScratch neighbour_scratch_;
  ForceLoop forces_;
  SolverCounters counters_;
  StageTimes times_;
  bool coupled_ = false;
};

}  // namespace blast::sph
