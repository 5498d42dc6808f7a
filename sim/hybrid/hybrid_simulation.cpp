// See hybrid_simulation.hpp. Step numbers refer to the list there.
#include "hybrid/hybrid_simulation.hpp"

#include <cmath>
#include <sstream>

#include "domain/symmetry.hpp"
#include "fvm/health_check.hpp"
#include "fvm/initial_conditions.hpp"
#include "hybrid/coupling_regions.hpp"
#include "hybrid/grid_transfer.hpp"
#include "hybrid/injection_map.hpp"
#include "run/fvm_simulation.hpp"
#include "sph/sph_simulation.hpp"

namespace blast {
namespace {

constexpr auto kActive = static_cast<std::int8_t>(ParticleRegion::active);
constexpr auto kBoundary = static_cast<std::int8_t>(ParticleRegion::boundary);
constexpr auto kInjected = static_cast<std::int8_t>(ParticleRegion::injected);
constexpr auto kCellFvm = static_cast<std::int8_t>(CellRegion::fvm_only);
constexpr auto kCellActive = static_cast<std::int8_t>(CellRegion::sph_active);

/// A sub-cycle that needs more SPH steps than this is reported as a failure, not waited for.
constexpr long kMaxSubSteps = 100000;

hybrid::FlagCriteria flag_criteria(const Scene& scene) {
  const HybridParams& p = scene.hybrid;
  hybrid::FlagCriteria c;
  c.mode = p.threshold_mode == HybridThresholdMode::absolute ? hybrid::ThresholdMode::absolute
                                                             : hybrid::ThresholdMode::normalised;
  c.threshold = {p.density_threshold, p.velocity_threshold, p.velocity_threshold,
                 p.pressure_threshold};
  // Normalised thresholds compare with the ambient gas where the local value is small.
  const IdealGas gas{scene.gamma};
  const double sound = gas.sound_speed(scene.ambient.density, scene.ambient.pressure);
  c.reference = {scene.ambient.density, sound, sound, scene.ambient.pressure};
  return c;
}

FvmParams coarse_params(const Scene& scene) {
  return scene.fvm;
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
  p.vx[n] = q.velocity_x;
  p.vy[n] = q.velocity_y;
  p.mass[n] = mass;
  p.energy[n] = q.pressure / ((gamma - 1.0) * q.density);
  p.region[n] = region;
  p.density[n] = q.density;
  p.pressure[n] = q.pressure;
  p.h[n] = smoothing_length;
}

}  // namespace

HybridSimulation::HybridSimulation(const Scene& scene)
    : scene_(scene),
      fvm_(make_geometry(scene), simulated_domain(scene.domain).boundary, IdealGas{scene.gamma},
           coarse_params(scene)),
      params_(scene.hybrid),
      criteria_(flag_criteria(scene)),
      spacing_(scene.domain.cell_size / scene.hybrid.beta) {
  set_initial_conditions(scene, fvm_.geometry(), fvm_.conserved());
  fvm_.update_primitives();
  // The SPH region of the initial state, filled with particles that carry the scene's own
  // initial state at their lattice sites (not the coarse cells' averages).
  region_ = current_regions();
  const GridGeometry& g = fvm_.geometry();
  sph::ParticleArrays particles;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::int8_t cell = region_[static_cast<std::size_t>(j) * g.nx + i];
      if (cell == kCellFvm) continue;
      for (const auto& site : hybrid::cell_sites(g, i, j, params_.beta)) {
        const Primitive q = state_at(scene, site[0], site[1]);
        append_particle(particles, next_id_++, site[0], site[1], q, q.density * spacing_ * spacing_,
                        scene.gamma, cell == kCellActive ? kActive : kBoundary,
                        scene.sph.kernel_factor * spacing_);
      }
    }
  }
  counters_.injected = static_cast<long>(particles.size());
  if (particles.size() > 0) {
    sph_ = std::make_unique<sph::GsphSolver>(std::move(particles), sph_box(scene),
                                             IdealGas{scene.gamma}, scene.sph);
  }
  counters_.peak_particles = particle_count();
}

HybridSimulation::~HybridSimulation() = default;

std::size_t HybridSimulation::particle_count() const {
  return sph_ ? sph_->real_count() : 0;
}

const sph::ParticleArrays* HybridSimulation::particle_arrays() const {
  return sph_ ? &sph_->particles() : nullptr;
}

std::vector<std::int8_t> HybridSimulation::current_regions() const {
  const GridGeometry& g = fvm_.geometry();
  return hybrid::coupling_regions(hybrid::flag_cells(g, fvm_.primitives(), criteria_), g.nx, g.ny,
                                  params_.active_width, params_.boundary_width);
}

double HybridSimulation::stable_time_step() {
  fvm_.update_primitives();
  return fvm_.cfl_time_step();
}

// Step 4 and 5: remove, retag, inject, and set the frozen boundary particles from the grid.
void HybridSimulation::update_particles(const std::vector<std::int8_t>& new_region) {
  const GridGeometry& g = fvm_.geometry();
  const PrimitiveFields& q = fvm_.primitives();
  const double gamma = scene_.gamma;
  sph::ParticleArrays fresh;
  sph::ParticleArrays& p = sph_ ? sph_->edit_particles() : fresh;

  // Remove particles outside the SPH region; note which cells still hold particles.
  std::vector<char> keep(p.size(), 0);
  std::vector<char> occupied(new_region.size(), 0);
  std::size_t kept = 0;
  for (std::size_t n = 0; n < p.size(); ++n) {
    const long cell = hybrid::containing_cell(g, p.x[n], p.y[n]);
    if (cell < 0 || new_region[static_cast<std::size_t>(cell)] == kCellFvm) continue;
    keep[n] = 1;
    ++kept;
    occupied[static_cast<std::size_t>(cell)] = 1;
    p.region[n] = new_region[static_cast<std::size_t>(cell)] == kCellActive ? kActive : kBoundary;
  }
  counters_.removed += static_cast<long>(p.size() - kept);
  p.compact(keep, kept);

  // Inject into cells that just joined the SPH region and hold no particle (a cell that is
  // re-entered by particles drifting in is not filled twice).
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * g.nx + i;
      if (new_region[c] == kCellFvm || region_[c] != kCellFvm || occupied[c]) continue;
      for (const auto& site : hybrid::cell_sites(g, i, j, params_.beta)) {
        const Primitive s = hybrid::interpolate_primitive(g, q, site[0], site[1]);
        append_particle(p, next_id_++, site[0], site[1], s, s.density * spacing_ * spacing_, gamma,
                        new_region[c] == kCellActive ? kInjected : kBoundary,
                        scene_.sph.kernel_factor * spacing_);
        ++counters_.injected;
      }
    }
  }

  // Frozen boundary particles take the new FVM state (Eq. 23); m = rho dx_SPH^2.
  for (std::size_t n = 0; n < p.size(); ++n) {
    if (p.region[n] != kBoundary) continue;
    const Primitive s = hybrid::interpolate_primitive(g, q, p.x[n], p.y[n]);
    p.vx[n] = s.velocity_x;
    p.vy[n] = s.velocity_y;
    p.mass[n] = s.density * spacing_ * spacing_;
    p.energy[n] = s.pressure / ((gamma - 1.0) * s.density);
  }

  if (!sph_ && p.size() > 0) {
    sph_ = std::make_unique<sph::GsphSolver>(std::move(fresh), sph_box(scene_), IdealGas{gamma},
                                             scene_.sph);
  } else if (sph_ && p.size() > 0) {
    sph_->refresh();
  }
  counters_.peak_particles = std::max(counters_.peak_particles, particle_count());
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
    sph_->advance(step);
    elapsed = last ? dt : elapsed + step;
    ++counters_.sub_steps;
    if (++steps > kMaxSubSteps) {
      sub_cycle_problem_ = "more than " + std::to_string(kMaxSubSteps) + " SPH sub-steps";
      return;
    }
  }
}

// Step 7: particles -> SPH-active cells.
void HybridSimulation::deposit(const std::vector<std::int8_t>& region) {
  if (!sph_ || sph_->real_count() == 0) return;
  const GridGeometry& g = fvm_.geometry();
  const sph::ParticleArrays& p = sph_->particles();
  const bool conservative = params_.deposit == HybridDeposit::conservative;
  // Conservative deposits take every particle, so that the active cells next to the boundary
  // ring see full tent weights; Eq. 24 averages the active particles only, as the paper does.
  std::vector<double> x, y, vx, vy, rho, pr, m, e;
  for (std::size_t n = 0; n < sph_->real_count(); ++n) {
    if (!conservative && p.region[n] == kBoundary) continue;
    x.push_back(p.x[n]), y.push_back(p.y[n]), vx.push_back(p.vx[n]), vy.push_back(p.vy[n]);
    rho.push_back(p.density[n]), pr.push_back(p.pressure[n]), m.push_back(p.mass[n]);
    e.push_back(p.energy[n]);
  }
  const hybrid::Deposit d =
      hybrid::deposit_particles(g, {x.size(), x.data(), y.data(), vx.data(), vy.data(), rho.data(),
                                    pr.data(), m.data(), e.data()});

  ConservedFields& u = fvm_.conserved();
  // A cell takes the particles' values where their tent weights cover it (a full lattice gives
  // beta^2); cells the particles have left keep the FVM's values.
  const double covered = 0.25 * params_.beta * params_.beta;
  Conserved fvm_sum{}, sph_sum{};
  std::vector<std::size_t> cells;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * g.nx + i;
      if (region[c] != kCellActive || d.weight[c] < covered) continue;
      const std::size_t k = g.index(i, j);
      cells.push_back(k);
      fvm_sum.density += u.density[k];
      fvm_sum.momentum_x += u.momentum_x[k];
      fvm_sum.momentum_y += u.momentum_y[k];
      fvm_sum.energy += u.energy[k];
      Conserved c_new;
      if (conservative) {
        c_new = {d.mass[c], d.momentum_x[c], d.momentum_y[c], d.energy[c]};
      } else {
        const double w = d.weight[c];
        c_new = fvm_.gas().to_conserved(
            {d.density[c] / w, d.velocity_x[c] / w, d.velocity_y[c] / w, d.pressure[c] / w});
      }
      u.density[k] = c_new.density;
      u.momentum_x[k] = c_new.momentum_x;
      u.momentum_y[k] = c_new.momentum_y;
      u.energy[k] = c_new.energy;
      sph_sum.density += c_new.density;
      sph_sum.momentum_x += c_new.momentum_x;
      sph_sum.momentum_y += c_new.momentum_y;
      sph_sum.energy += c_new.energy;
    }
  }
  if (!conservative || cells.empty() || !(sph_sum.density > 0.0)) return;

  // Match the FVM's budget of the active region (the FVM fluxes through its edge are the
  // conservation law's word; SPH gives the shape inside): scale the mass, shift the velocity
  // uniformly for the momentum, scale the internal energy for the energy.
  const double mass_factor = fvm_sum.density / sph_sum.density;
  const double shift_x = (fvm_sum.momentum_x - mass_factor * sph_sum.momentum_x) / fvm_sum.density;
  const double shift_y = (fvm_sum.momentum_y - mass_factor * sph_sum.momentum_y) / fvm_sum.density;
  double kinetic = 0.0, total = 0.0;
  for (std::size_t k : cells) {
    u.density[k] *= mass_factor;
    u.momentum_x[k] *= mass_factor;
    u.momentum_y[k] *= mass_factor;
    u.energy[k] *= mass_factor;
    const double vx_old = u.momentum_x[k] / u.density[k], vy_old = u.momentum_y[k] / u.density[k];
    u.momentum_x[k] += u.density[k] * shift_x;
    u.momentum_y[k] += u.density[k] * shift_y;
    u.energy[k] += u.density[k] * (vx_old * shift_x + vy_old * shift_y +
                                   0.5 * (shift_x * shift_x + shift_y * shift_y));
    kinetic += 0.5 * (u.momentum_x[k] * u.momentum_x[k] + u.momentum_y[k] * u.momentum_y[k]) /
               u.density[k];
    total += u.energy[k];
  }
  const double energy_factor = (fvm_sum.energy - kinetic) / (total - kinetic);
  counters_.largest_mass_correction =
      std::max(counters_.largest_mass_correction, std::abs(mass_factor - 1.0));
  if (!(energy_factor > 0.0)) return;  // leave it to the health check rather than invent energy
  counters_.largest_energy_correction =
      std::max(counters_.largest_energy_correction, std::abs(energy_factor - 1.0));
  for (std::size_t k : cells) {
    const double cell_kinetic =
        0.5 * (u.momentum_x[k] * u.momentum_x[k] + u.momentum_y[k] * u.momentum_y[k]) /
        u.density[k];
    u.energy[k] = cell_kinetic + energy_factor * (u.energy[k] - cell_kinetic);
  }
}

void HybridSimulation::advance(double dt) {
  fvm_.advance(dt);  // 1
  fvm_.update_primitives();
  const std::vector<std::int8_t> new_region = current_regions();  // 2, 3
  update_particles(new_region);                                   // 4, 5
  region_ = new_region;
  sub_cycle(dt);          // 6
  deposit(region_);       // 7
  ++counters_.fvm_steps;  // 8: conserved cells are the state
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
  if (!sph_) return ParticleView{};
  const sph::ParticleArrays& p = sph_->particles();
  ParticleView v;
  v.count = sph_->real_count();
  v.id = p.id.data();
  v.position_x = p.x.data();
  v.position_y = p.y.data();
  v.velocity_x = p.vx.data();
  v.velocity_y = p.vy.data();
  v.density = p.density.data();
  v.pressure = p.pressure.data();
  v.internal_energy = p.energy.data();
  v.mass = p.mass.data();
  v.smoothing_length = p.h.data();
  v.region = p.region.data();
  return v;
}

std::vector<PlanItem> HybridSimulation::plan() const {
  const GridGeometry& g = fvm_.geometry();
  std::ostringstream grid, sph, coupling;
  grid << g.nx << " x " << g.ny << " coarse cells of " << g.dx << ", " << g.ghost_cells
       << " ghost cells";
  sph << "GSPH particles of spacing " << spacing_ << " (beta " << params_.beta << "), "
      << particle_count() << " at the start";
  coupling << (params_.threshold_mode == HybridThresholdMode::absolute ? "absolute" : "normalised")
           << " thresholds (rho " << params_.density_threshold << ", v "
           << params_.velocity_threshold << ", p " << params_.pressure_threshold
           << "), active width " << params_.active_width << ", boundary width "
           << params_.boundary_width << ", deposit " << hybrid_deposit_name(params_.deposit);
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
      {"hybrid SPH sub-steps", static_cast<double>(counters_.sub_steps)},
      {"hybrid largest mass correction (conservative deposit)", counters_.largest_mass_correction},
      {"hybrid largest energy correction (conservative deposit)",
       counters_.largest_energy_correction}};
}

}  // namespace blast
