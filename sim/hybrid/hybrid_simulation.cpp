// See hybrid_simulation.hpp. Step numbers refer to the list there.
#include "hybrid/hybrid_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "domain/symmetry.hpp"
#include "fvm/health_check.hpp"
#include "fvm/initial_conditions.hpp"
#include "hybrid/grid_transfer.hpp"
#include "hybrid/injection_map.hpp"
#include "hybrid/region_codes.hpp"
#include "run/fvm_simulation.hpp"
#include "sph/mass_splitting.hpp"
#include "sph/sph_simulation.hpp"

namespace blast {

using namespace hybrid_codes;

namespace {

/// A sub-cycle that needs more SPH steps than this is reported as a failure, not waited for.
constexpr long kMaxSubSteps = 100000;

/// A boundary cell whose particles hold less than this fraction of its FVM mass (the gas has
/// drifted out of it, into the active cells) is laid anew on the lattice. Measured on the planar
/// blast of update_particles' comment (a strip of length 4, t = 0.25): 0.3 -> coarse-cell L1
/// 0.134, 0.5 -> 0.080, 0.8 -> 0.154 (coarse FVM alone 0.084).
constexpr double kRefillFraction = 0.5;

hybrid::FlagCriteria flag_criteria(const Scene& scene) {
  const HybridParams& p = scene.hybrid;
  hybrid::FlagCriteria c;
  c.mode = p.threshold_mode == HybridThresholdMode::absolute ? hybrid::ThresholdMode::absolute
                                                             : hybrid::ThresholdMode::normalised;
  c.threshold = {p.density_threshold, p.velocity_threshold, p.velocity_threshold,
                 p.pressure_threshold};
  // Normalised thresholds compare with a reference where the local value is smaller (see
  // flagging.hpp): the smallest density, pressure and sound speed of the initial states (the
  // ambient gas and the regions). In a blast that is the ambient air; in Sod's tube the
  // low-pressure side — with the dense left side as the reference, the contact's jump of 0.16
  // was a normalised 0.05 per cell and left to the coarse FVM, which smeared it.
  const SmallestInitialState smallest = smallest_initial_state(scene);
  c.reference = {smallest.density, smallest.sound_speed, smallest.sound_speed, smallest.pressure};
  c.gamma = scene.gamma;
  c.flag_expanding = p.flag_expanding;
  return c;
}

FvmParams coarse_params(const Scene& scene) {
  return scene.fvm;
}

/// Particle n takes the gas state q: velocity, density, pressure, specific energy and sound
/// speed. The sound speed is read by the pair forces (the strong-shock test, the
/// reconstruction's levers, conduction), and for a boundary particle it must be its FVM
/// state's: the EOS pass (active particles only) does not set it. (The ring once had 0 there.)
void take_gas_state(sph::ParticleArrays& p, std::size_t n, const Primitive& q,
                    const IdealGas& gas) {
  p.vx[n] = q.velocity_x;
  p.vy[n] = q.velocity_y;
  p.density[n] = q.density;
  p.pressure[n] = q.pressure;
  p.energy[n] = gas.specific_internal_energy(q.density, q.pressure);
  p.sound_speed[n] = gas.sound_speed(q.density, q.pressure);
}

/// Appends a particle on the lattice; h = eta dx_SPH until the solver's pilot density sets it.
void append_particle(sph::ParticleArrays& p, std::int64_t id, double x, double y,
                     const Primitive& q, double mass, double gamma, std::int8_t region,
                     double smoothing_length) {
  const std::size_t n = p.size();
  p.resize(n + 1);
  p.id[n] = id;
  p.x[n] = x;
  p.y[n] = y;
  p.mass[n] = mass;
  p.region[n] = region;
  take_gas_state(p, n, q, IdealGas{gamma});
  p.h[n] = smoothing_length;
}

/// The particles [first, end) laid in one cell take its exact content: their masses are scaled
/// to the cell's mass and their internal energies to its total energy, keeping the shape of the
/// interpolated (Eq. 23) profile. Bilinear values at the sites do not average to the cell value
/// where the field is curved (at a shock), and the difference would be mass created or lost by
/// the coupling.
void match_cell_content(sph::ParticleArrays& p, std::size_t first, const ConservedFields& u,
                        std::size_t cell, double cell_area) {
  double mass = 0.0, kinetic = 0.0, internal = 0.0;
  for (std::size_t n = first; n < p.size(); ++n) mass += p.mass[n];
  if (!(mass > 0.0)) return;
  const double mass_factor = u.density[cell] * cell_area / mass;
  for (std::size_t n = first; n < p.size(); ++n) {
    p.mass[n] *= mass_factor;
    kinetic += 0.5 * p.mass[n] * (p.vx[n] * p.vx[n] + p.vy[n] * p.vy[n]);
    internal += p.mass[n] * p.energy[n];
  }
  const double energy_factor = (u.energy[cell] * cell_area - kinetic) / internal;
  if (!(energy_factor > 0.0)) return;  // a cell of (nearly) pure kinetic energy: keep the shape
  for (std::size_t n = first; n < p.size(); ++n) p.energy[n] *= energy_factor;
}

}  // namespace

HybridSimulation::HybridSimulation(const Scene& scene)
    : scene_(scene),
      fvm_(make_geometry(scene), simulated_domain(scene.domain).boundary, IdealGas{scene.gamma},
           coarse_params(scene)),
      params_(scene.hybrid),
      criteria_(flag_criteria(scene)),
      spacing_(scene.domain.cell_size / scene.hybrid.beta),
      sides_(hybrid::grid_sides(simulated_domain(scene.domain).boundary)) {
  set_initial_conditions(scene, fvm_.geometry(), fvm_.conserved());
  fvm_.update_primitives();
  // The SPH region of the initial state, filled with particles that carry the scene's own
  // initial state on the particle lattice (not the coarse cells' averages): the lattice squares
  // are the cells of a grid of the particle spacing, filled as FVM cells are (area-weighted
  // where a charge's edge cuts them), as the stand-alone SPH lattice is. Point values would
  // put the charge's full pressure ratio (2e8 for 1 kt) between two neighbours.
  region_ = current_regions();
  const GridGeometry& g = fvm_.geometry();
  GridGeometry fine;
  fine.nx = g.nx * params_.beta;
  fine.ny = g.ny * params_.beta;
  fine.ghost_cells = 0;
  fine.x_min = g.x_min;
  fine.y_min = g.y_min;
  fine.dx = fine.dy = spacing_;
  ConservedFields lattice;
  lattice.resize(fine.size());
  set_initial_conditions(scene, fine, lattice);
  // Squares far heavier than the air's (the charge) are laid as n x n lighter particles, as in
  // the stand-alone lattice (sph/mass_splitting.hpp).
  const IdealGas gas{scene.gamma};
  const sph::MassSplitting splitting = sph::mass_splitting(scene, spacing_);
  sph::ParticleArrays particles;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::int8_t cell = region_[static_cast<std::size_t>(j) * g.nx + i];
      if (cell == kCellFvm) continue;
      const auto sites = hybrid::cell_sites(g, i, j, params_.beta);
      for (int b = 0; b < params_.beta; ++b) {
        for (int a = 0; a < params_.beta; ++a) {
          const auto& site = sites[static_cast<std::size_t>(b * params_.beta + a)];
          const std::size_t k = fine.index(i * params_.beta + a, j * params_.beta + b);
          const sph::LatticeSquare square{
              site[0],
              site[1],
              spacing_,
              gas.to_primitive({lattice.density[k], lattice.momentum_x[k], lattice.momentum_y[k],
                                lattice.energy[k]}),
              cell == kCellActive ? kActive : kBoundary,
              scene.sph.kernel_factor};
          const int laid = sph::append_lattice_square(particles, square, gas, splitting, next_id_);
          if (cell == kCellActive) counters_.injected += laid;
        }
      }
    }
  }
  if (particles.size() > 0) {
    sph_ = std::make_unique<sph::GsphSolver>(std::move(particles), sph_box(scene),
                                             IdealGas{scene.gamma}, scene.sph);
    sph_->set_coupled(true);
  }
  initial_particles_ = particle_count();
  counters_.peak_particles = initial_particles_;
}

HybridSimulation::~HybridSimulation() = default;

std::size_t HybridSimulation::particle_count() const {
  return sph_ ? sph_->real_count() : 0;
}

const sph::ParticleArrays* HybridSimulation::particle_arrays() const {
  return sph_ ? &sph_->particles() : nullptr;
}

double HybridSimulation::stable_time_step() {
  fvm_.update_primitives();
  return fvm_.cfl_time_step();
}

// Steps 4 and 5. A particle keeps its place and its mass whatever its cell's role: it is
// active in an active cell and a boundary particle in a boundary cell, where it takes the FVM's
// state at its position (Eq. 23: velocity, density, pressure, hence specific energy) and is
// frozen during the sub-steps; in an FVM-only cell it goes. Lattices are laid (at the injection
// map's sites, with the FVM's state) only in cells entering the SPH region from FVM-only, and
// in boundary cells the gas has emptied below kRefillFraction of their FVM mass.
//
// Why the particles keep their places: the ring was once laid anew on the lattice every FVM step
// (and a cell re-entering the active set took a fresh lattice too). Behind a blast's shock the
// active particles are compressed along the flow, to about 1/4.6 of the lattice spacing and
// the same mass; the lattice particles laid next to them held 4.6 times their mass, those that
// drifted in joined them, and as the band moved on every step re-laid the coarse FVM's state
// where SPH's had been. On a planar blast off a wall (tests/stability/planar_blast_test.cpp,
// the blast scenes' coupling) the coarse cells' L1 density was 0.670 at t = 0.25 against the
// coarse FVM alone's 0.057, with particles at 13.2 (the strong-shock limit is 6), the shock
// three cells ahead and the run non-physical just after t = 0.5; with the particles kept:
// 0.056, 4.87 and 0.2 cells, and at t = 0.5 0.060 against 0.073 with the shock on the
// reference's (the session notes of 18 Dec 2026 list the variants measured).
// During the sub-steps the boundary particles drift with their frozen velocity
// (GsphSolver::set_coupled), so that they follow the active particles they support instead of
// opening a gap upstream of them; one that drifted into an active cell joins the active ones.
void HybridSimulation::update_particles(const std::vector<std::int8_t>& new_region) {
  const GridGeometry& g = fvm_.geometry();
  const PrimitiveFields& q = fvm_.primitives();
  const double gamma = scene_.gamma;
  sph::ParticleArrays fresh;
  sph::ParticleArrays& p = sph_ ? sph_->edit_particles() : fresh;
  const auto boundary_cell = static_cast<std::int8_t>(CellRegion::sph_boundary);
  const std::size_t cells = static_cast<std::size_t>(g.nx) * g.ny;

  // The mass each SPH cell of the new regions holds in the particles already there.
  std::vector<long> cell_of(p.size(), -1);
  std::vector<double> held_mass(cells, 0.0);
  for (std::size_t n = 0; n < p.size(); ++n) {
    const long cell = hybrid::containing_cell(g, p.x[n], p.y[n]);
    cell_of[n] = cell;
    if (cell >= 0 && new_region[static_cast<std::size_t>(cell)] != kCellFvm) {
      held_mass[static_cast<std::size_t>(cell)] += p.mass[n];
    }
  }
  // The cells laid anew on the lattice (their particles, if any, go).
  std::vector<char> lay(cells, 0);
  if (left_at_.size() != cells) left_at_.assign(cells, -1);
  const long step = counters_.fvm_steps;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * g.nx + i;
      if (new_region[c] == kCellFvm) {
        if (region_[c] != kCellFvm) left_at_[c] = step;
        continue;
      }
      const bool entering = region_[c] == kCellFvm;
      if (entering && left_at_[c] >= 0 && step - left_at_[c] <= kQuickReentrySteps) {
        ++counters_.quick_reentries;
      }
      const bool emptied =
          new_region[c] == boundary_cell &&
          held_mass[c] < kRefillFraction * fvm_.conserved().density[g.index(i, j)] * g.cell_area();
      lay[c] = entering || emptied ? 1 : 0;
    }
  }

  std::vector<char> keep(p.size(), 0);
  long left_sph = 0;
  for (std::size_t n = 0; n < p.size(); ++n) {
    const long cell = cell_of[n];
    const bool stays = cell >= 0 && new_region[static_cast<std::size_t>(cell)] != kCellFvm &&
                       !lay[static_cast<std::size_t>(cell)];
    if (!stays) {
      if (p.region[n] != kBoundary) ++left_sph;
      continue;
    }
    keep[n] = 1;
    if (new_region[static_cast<std::size_t>(cell)] == kCellActive) {
      if (p.region[n] == kBoundary) ++counters_.inflow;
      p.region[n] = kActive;  // last step's injected ones too
      continue;
    }
    p.region[n] = kBoundary;
    take_gas_state(p, n, hybrid::interpolate_primitive(g, q, p.x[n], p.y[n]), fvm_.gas());
  }
  counters_.removed += left_sph;
  p.compact(keep, p.size());

  // (An active cell the gas has emptied, as the centre of a blast, is not laid anew: a lattice
  // of near-vacuum particles among the sparse old ones does not survive.)
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * g.nx + i;
      if (!lay[c]) continue;
      const bool boundary = new_region[c] == boundary_cell;
      const std::size_t first = p.size();
      for (const auto& site : hybrid::cell_sites(g, i, j, params_.beta)) {
        const Primitive s = hybrid::interpolate_primitive(g, q, site[0], site[1]);
        append_particle(p, next_id_++, site[0], site[1], s, s.density * spacing_ * spacing_, gamma,
                        boundary ? kBoundary : kInjected, scene_.sph.kernel_factor * spacing_);
        if (!boundary) ++counters_.injected;
      }
      if (params_.deposit == HybridDeposit::conservative) {
        match_cell_content(p, first, fvm_.conserved(), g.index(i, j), g.cell_area());
      }
    }
  }

  lay_outflow_ring(new_region, p);

  if (!sph_ && p.size() > 0) {
    sph_ = std::make_unique<sph::GsphSolver>(std::move(fresh), sph_box(scene_), IdealGas{gamma},
                                             scene_.sph);
    sph_->set_coupled(true);
  } else if (sph_) {
    // With a pilot density: the particles kept from the deposit's refresh already have one,
    // but without this one for the laid and the boundary particles (h of their lattice, or of
    // their old density) the hybrid LeBlanc tube went non-physical at step 24, and seed-blast's
    // quadrant left the full domain's by 1.4e-7 in five steps (1e-10 with it). Also when no
    // particle is left, so that the solver counts none (it kept its old count, and the next
    // sub-step grew the empty arrays back to it with zeros: a planar blast's run stopped when
    // its shock had left the domain).
    sph_->refresh();
  }
  counters_.peak_particles = std::max(counters_.peak_particles, particle_count());
}

// Where the SPH region reaches an outflow side, the boundary ring goes on beyond it:
// boundary_width ghost cells deep, on the lattice, with the state of the nearest interior cells
// (zero gradient, the FVM's own outflow condition). Without them the particles at the side had
// half a kernel of neighbours: their summation density fell, the deposit put that deficit in
// the edge cells, the flags saw it, and the SPH region never left with a shock that had gone
// out (hybrid Sod through an open end: the post-shock state 38 % off in the last cells, 592
// particles still there). These particles only support the ones inside: they are frozen, are
// not deposited, and are laid anew every step.
void HybridSimulation::lay_outflow_ring(const std::vector<std::int8_t>& new_region,
                                        sph::ParticleArrays& p) {
  const GridGeometry& g = fvm_.geometry();
  const int depth = params_.boundary_width;
  const int i_low = sides_.open(0) ? -depth : 0, i_high = sides_.open(1) ? g.nx + depth : g.nx;
  const int j_low = sides_.open(2) ? -depth : 0, j_high = sides_.open(3) ? g.ny + depth : g.ny;
  const PrimitiveFields& q = fvm_.primitives();
  for (int j = j_low; j < j_high; ++j) {
    for (int i = i_low; i < i_high; ++i) {
      const bool inside = i >= 0 && i < g.nx && j >= 0 && j < g.ny;
      if (inside) continue;
      const int ci = std::clamp(i, 0, g.nx - 1), cj = std::clamp(j, 0, g.ny - 1);
      if (new_region[static_cast<std::size_t>(cj) * g.nx + ci] == kCellFvm) continue;
      // Only where the gas leaves or rests: frozen particles drift with their velocity, and
      // where the gas enters they would drift in and join the active ones on top of the gas
      // already there (Toro's test 5, which streams in at both ends, gained 130 % of its
      // mass). Those sides are held instead (hold_inflow_sides).
      const bool in_x = (i < 0 && streams_in(ci, cj, 0)) || (i >= g.nx && streams_in(ci, cj, 1));
      const bool in_y = (j < 0 && streams_in(ci, cj, 2)) || (j >= g.ny && streams_in(ci, cj, 3));
      if (in_x || in_y) continue;
      for (const auto& site : hybrid::cell_sites(g, i, j, params_.beta)) {
        // The state at the site's projection on the interior cell centres.
        const double x = std::clamp(site[0], g.x_center(0), g.x_center(g.nx - 1));
        const double y = std::clamp(site[1], g.y_center(0), g.y_center(g.ny - 1));
        const Primitive s = hybrid::interpolate_primitive(g, q, x, y);
        append_particle(p, next_id_++, site[0], site[1], s, s.density * spacing_ * spacing_,
                        scene_.gamma, kBoundary, scene_.sph.kernel_factor * spacing_);
      }
    }
  }
}

// Step 6: SPH sub-steps until the SPH time reaches the FVM time.
void HybridSimulation::sub_cycle(double dt) {
  if (!sph_ || sph_->real_count() == 0) return;
  double elapsed = 0.0;
  long steps = 0;
  while (elapsed < dt) {
    double step = sph_->stable_time_step();
    if (!(step > 0.0) || !std::isfinite(step)) {
      // No active particle (all frozen): nothing moves.
      if (std::isinf(step)) return;
      sub_cycle_problem_ = "SPH time step " + std::to_string(step);
      return;
    }
    const bool last = elapsed + step >= dt * (1.0 - 1e-12);
    if (last) step = dt - elapsed;
    // The conservative deposit (step 7) reads the particles' masses, velocities and energies,
    // then corrects them and refreshes the particles (a pilot density, h, lists, densities):
    // the closing of the last sub-step would be redone there. So that step only moves them.
    sph_->advance(step, last && params_.deposit == HybridDeposit::conservative
                            ? sph::AfterStep::walls_only
                            : sph::AfterStep::prepared);
    elapsed = last ? dt : elapsed + step;
    ++counters_.sub_steps;
    if (++steps > kMaxSubSteps) {
      sub_cycle_problem_ = "more than " + std::to_string(kMaxSubSteps) + " SPH sub-steps";
      return;
    }
  }
}

void HybridSimulation::advance(double dt) {
  step_times_.time("1 fvm step", [&] {
    fvm_.advance(dt);
    fvm_.update_primitives();
  });
  long held = 0;
  const std::vector<std::int8_t> new_region =
      step_times_.time("2-3 flags and regions", [&] { return current_regions(&held); });
  counters_.held_cells += held;
  step_times_.time("4-5 injection, removal, FVM -> SPH (with a refresh of the particles)",
                   [&] { update_particles(new_region); });
  region_ = new_region;
  step_times_.time("6 SPH sub-steps", [&] { sub_cycle(dt); });
  step_times_.time("7 deposit SPH -> FVM (with a refresh of the particles)",
                   [&] { deposit(region_); });
  ++counters_.fvm_steps;  // 8: conserved cells are the state
}

std::vector<std::pair<std::string, double>> HybridSimulation::step_phases() const {
  std::vector<std::pair<std::string, double>> phases = step_times_.entries();
  // The SPH solver's stages over 4-7: the refreshes are the closing stages of a step (walls
  // and sort to summation density).
  if (sph_) {
    for (auto& stage : sph_->stage_times().named("sph in 4-7: ")) {
      phases.push_back(std::move(stage));
    }
  }
  return phases;
}

std::optional<std::string> HybridSimulation::health_problem() const {
  if (!sub_cycle_problem_.empty()) return sub_cycle_problem_;
  if (auto bad = find_bad_cell(fvm_.geometry(), fvm_.conserved(), fvm_.gas())) {
    return bad->describe();
  }
  if (!sph_) return std::nullopt;
  const sph::ParticleArrays& p = sph_->particles();
  for (std::size_t n = 0; n < sph_->real_count(); ++n) {
    const bool good = std::isfinite(p.density[n]) && std::isfinite(p.pressure[n]) &&
                      std::isfinite(p.x[n]) && std::isfinite(p.y[n]) && p.density[n] > 0.0 &&
                      p.pressure[n] > 0.0;
    if (!good) {
      std::ostringstream out;
      out << "particle " << p.id[n] << " at (" << p.x[n] << ", " << p.y[n] << "): density "
          << p.density[n] << ", pressure " << p.pressure[n];
      return out.str();
    }
  }
  return std::nullopt;
}

Totals HybridSimulation::totals() const {
  return grid_totals(fvm_.geometry(), fvm_.conserved());
}

std::optional<GridView> HybridSimulation::grid() const {
  return GridView{&fvm_.geometry(), &fvm_.conserved(), &region_};
}

std::optional<ParticleView> HybridSimulation::particles() const {
  ParticleView view;
  if (sph_) view = sph::particle_view(sph_->particles(), sph_->real_count());
  view.next_id = next_id_;
  return view;
}

std::vector<PlanItem> HybridSimulation::plan() const {
  const GridGeometry& g = fvm_.geometry();
  std::ostringstream grid, sph, coupling;
  grid << g.nx << " x " << g.ny << " coarse cells of " << g.dx << ", " << g.ghost_cells
       << " ghost cells";
  sph << "GSPH particles of spacing " << spacing_ << " (beta " << params_.beta << "), "
      << initial_particles_ << " at the start";
  coupling << (params_.threshold_mode == HybridThresholdMode::absolute ? "absolute" : "normalised")
           << " thresholds (rho " << params_.density_threshold << ", v "
           << params_.velocity_threshold << ", p " << params_.pressure_threshold
           << "), active width " << params_.active_width << ", boundary width "
           << params_.boundary_width << ", gap fill " << params_.gap_fill << ", deposit "
           << hybrid_deposit_name(params_.deposit);
  if (params_.hold_fraction > 0.0) {
    coupling << ", leaving cells held in gaps while " << params_.hold_fraction
             << " x the thresholds hold them";
  } else {
    coupling << ", no hold of leaving cells";
  }
  return {{"hybrid grid", grid.str()},
          {"hybrid particles", sph.str()},
          {"hybrid coupling", coupling.str()}};
}

std::vector<std::pair<std::string, double>> HybridSimulation::counters() const {
  return {
      {"hybrid particles now", static_cast<double>(particle_count())},
      {"hybrid particles at most", static_cast<double>(counters_.peak_particles)},
      {"hybrid particles injected", static_cast<double>(counters_.injected)},
      {"hybrid particles removed", static_cast<double>(counters_.removed)},
      {"hybrid boundary particles that became active", static_cast<double>(counters_.inflow)},
      {"hybrid SPH sub-steps", static_cast<double>(counters_.sub_steps)},
      {"hybrid largest mass correction (conservative deposit)", counters_.largest_mass_correction},
      {"hybrid largest energy correction (conservative deposit)",
       counters_.largest_energy_correction},
      {"hybrid steps whose budget mixed whole states (conservative deposit)",
       static_cast<double>(counters_.mixed_budget_steps)},
      {"hybrid budget mixtures not solved (the FVM's states taken)",
       static_cast<double>(counters_.unconverged_mixtures)},
      {"hybrid cells laid anew within " + std::to_string(kQuickReentrySteps) +
           " FVM steps of leaving the SPH region",
       static_cast<double>(counters_.quick_reentries)},
      {"hybrid cells held in the SPH region as they would have left it (summed over the steps)",
       static_cast<double>(counters_.held_cells)}};
}

// A restart: the grid, its regions and the particles as saved. Everything the next step reads
// is in the state: the conserved cells (primitives are recomputed from them before use), the
// regions the particles were laid for, and the particles in their saved order with their h.
// The next id is the saved one (/particles attribute next_id), or one past the largest saved
// id in a state written without it. (The newest particles may have gone before the save - a
// lattice laid in a cell that the band left at the next step - so the largest saved id alone
// would number later particles differently from the uninterrupted run.)
void HybridSimulation::restore(const StateSnapshot& snapshot) {
  if (!snapshot.grid) throw std::runtime_error("the state has no grid to restore the hybrid from");
  const StateSnapshot::Grid& s = *snapshot.grid;
  const GridGeometry& g = fvm_.geometry();
  if (s.nx != g.nx || s.ny != g.ny || s.x_min != g.x_min || s.y_min != g.y_min || s.dx != g.dx ||
      s.dy != g.dy) {
    throw std::runtime_error("the state's grid is not the scene's coarse grid");
  }
  if (snapshot.gamma != fvm_.gas().gamma) {
    throw std::runtime_error("the state's gamma " + std::to_string(snapshot.gamma) +
                             " is not the scene's " + std::to_string(fvm_.gas().gamma));
  }
  const std::size_t cells = static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny);
  if (s.region.size() != cells) {
    throw std::runtime_error("the state has no SPH regions per cell; a hybrid state needs them");
  }
  copy_saved_grid(s, g, fvm_.conserved());
  fvm_.update_primitives();
  region_ = s.region;
  left_at_.clear();  // the saved run's history of the regions is not in the state
  sub_cycle_problem_.clear();

  next_id_ = snapshot.particles ? snapshot.particles->next_id.value_or(0) : 0;
  if (!snapshot.particles || snapshot.particles->id.empty()) {
    sph_.reset();
    return;
  }
  sph::ParticleArrays p = sph::particles_from_snapshot(*snapshot.particles);
  next_id_ = std::max(next_id_, *std::max_element(p.id.begin(), p.id.end()) + 1);
  if (!sph_) {
    sph_ =
        std::make_unique<sph::GsphSolver>(p, sph_box(scene_), IdealGas{scene_.gamma}, scene_.sph);
    sph_->set_coupled(true);
  }
  sph_->restore(std::move(p));
  counters_.peak_particles = std::max(counters_.peak_particles, particle_count());
}

}  // namespace blast
