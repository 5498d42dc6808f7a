// See sph_simulation.hpp.
#include "sph/sph_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "domain/symmetry.hpp"
#include "sph/lattice.hpp"
#include "sph/lattice_growth.hpp"

namespace blast {

sph::Box sph_box(const Scene& scene) {
  const Domain d = simulated_domain(scene.domain);  // the quadrant, with its mirror walls
  return {d.x_min, d.x_max, d.y_min, d.y_max, d.boundary};
}

namespace {

/// The lattice of the simulated domain as a grid of spacing-sized squares, for DomainGrowth.
GridGeometry lattice_grid(const Scene& scene, double spacing) {
  const Domain d = simulated_domain(scene.domain);
  GridGeometry g;
  g.nx = static_cast<int>(std::lround((d.x_max - d.x_min) / spacing));
  g.ny = static_cast<int>(std::lround((d.y_max - d.y_min) / spacing));
  g.ghost_cells = 1;
  g.x_min = d.x_min;
  g.y_min = d.y_min;
  g.dx = g.dy = spacing;
  return g;
}

/// Whether every region lies inside `box` shrunk by `margin` on the sides marked in `sides` (the
/// others are the domain's own, e.g. a quadrant's mirror walls). A half-plane never does.
bool regions_inside(const Scene& scene, const Domain& box, double margin,
                    const std::array<bool, 4>& sides) {
  for (const Region& r : scene.regions) {
    std::array<double, 4> extent{};  // x0, x1, y0, y1
    if (r.shape == RegionShape::half_plane) return false;
    if (r.shape == RegionShape::box) extent = r.box;
    if (r.shape == RegionShape::circle) {
      extent = {r.center[0] - r.radius, r.center[0] + r.radius, r.center[1] - r.radius,
                r.center[1] + r.radius};
    }
    if ((sides[0] && extent[0] < box.x_min + margin) ||
        (sides[1] && extent[1] > box.x_max - margin) ||
        (sides[2] && extent[2] < box.y_min + margin) ||
        (sides[3] && extent[3] > box.y_max - margin)) {
      return false;
    }
  }
  return true;
}

}  // namespace

SphSimulation::SphSimulation(const Scene& scene)
    : scene_(scene),
      spacing_(sph::particle_spacing(scene)),
      ambient_sound_speed_(IdealGas{scene.gamma}.sound_speed(scene.ambient.density,
                                                              scene.ambient.pressure)) {
  if (scene.growth.enabled) {
    const Domain d = simulated_domain(scene.domain);
    growth_.emplace(scene.growth, lattice_grid(scene, spacing_), d.boundary, *scene.probes.center);
    // The charge's energy is spread over the lattice squares it covers: lay it whole.
    const double margin = scene.growth.margin_cells * spacing_;
    while (!regions_inside(scene, current_box(), margin, growth_->growable_sides()) &&
           growth_->grow()) {
    }
  }
  sph::ParticleArrays particles = sph::make_lattice(scene, current_box());
  solver_ = std::make_unique<sph::GsphSolver>(std::move(particles), solver_box(),
                                              IdealGas{scene.gamma}, scene.sph);
  // The solver's first h may already need a wider box (mirror ghosts).
  if (growth_) grow_while_near_edge();
}

Domain SphSimulation::current_box() const {
  Domain d = simulated_domain(scene_.domain);
  if (!growth_) return d;
  const GridGeometry g = growth_->geometry();
  d.x_min = g.x_min;
  d.y_min = g.y_min;
  // The far sides as the lattice's faces, exactly the domain's where the window reached it.
  const CellWindow& w = growth_->window();
  const GridGeometry full = lattice_grid(scene_, spacing_);
  if (w.i_end < full.nx) d.x_max = full.x_min + w.i_end * spacing_;
  if (w.j_end < full.ny) d.y_max = full.y_min + w.j_end * spacing_;
  d.boundary = growth_->boundaries();
  return d;
}

sph::Box SphSimulation::solver_box() const {
  const Domain d = current_box();
  return {d.x_min, d.x_max, d.y_min, d.y_max, d.boundary};
}

void SphSimulation::advance(double dt) {
  solver_->advance(dt);
  time_ += dt;
  ++steps_;
  if (growth_) grow_while_near_edge();
}

bool SphSimulation::narrower_than_mirror_ghosts() const {
  // A mirror wall's ghosts reach 2 support h_max (the pilot density) from it, and the box must
  // be wider than that (sph/ghosts.cpp). The charge's edge particles get large h (a mass of
  // rho_charge dx^2 among ambient neighbours): a quadrant's first window may be too narrow.
  // Twice that reach leaves room for h to grow within a step.
  const sph::ParticleArrays& particles = solver_->particles();
  double h_max = 0.0;
  for (std::size_t k = 0; k < solver_->real_count(); ++k) h_max = std::max(h_max, particles.h[k]);
  const double reach = 4.0 * solver_->kernel_support() * h_max;
  const Domain box = current_box();
  auto mirrored = [&](Side s) { return box.boundary[static_cast<int>(s)] == BoundaryKind::reflect; };
  return ((mirrored(Side::x_low) || mirrored(Side::x_high)) && box.x_max - box.x_min <= reach) ||
         ((mirrored(Side::y_low) || mirrored(Side::y_high)) && box.y_max - box.y_min <= reach);
}

void SphSimulation::grow_while_near_edge() {
  const DomainGrowthParams& p = scene_.growth;
  while (true) {
    const bool narrow = narrower_than_mirror_ghosts();
    if (!narrow && !sph::particle_disturbance_near_edge(
                       solver_->particles(), solver_->real_count(), current_box(),
                       p.margin_cells * spacing_, p.threshold * ambient_sound_speed_,
                       growth_->growable_sides())) {
      break;
    }
    const Domain old_box = current_box();
    if (!growth_->grow()) break;
    const Domain box = current_box();
    sph::grow_lattice(solver_->edit_particles(), scene_, old_box, box);
    solver_->set_box(solver_box());
    solver_->refresh();
    std::ostringstream event;
    event.precision(9);
    event << "step " << steps_ << ", t = " << time_ << ": domain grown to " << growth_->size()
          << " ([" << box.x_min << ", " << box.x_max << "] x [" << box.y_min << ", " << box.y_max
          << "], " << solver_->real_count() << " particles): ";
    if (narrow) {
      event << "the mirror walls' ghosts need a wider box";
    } else {
      event << "a particle within " << p.margin_cells << " spacings of an edge moves faster than "
            << p.threshold << " x the ambient sound speed";
    }
    events_.push_back(event.str());
  }
}

std::optional<std::string> SphSimulation::health_problem() const {
  const sph::ParticleArrays& p = solver_->particles();
  for (std::size_t i = 0; i < solver_->real_count(); ++i) {
    const char* what = nullptr;
    if (!std::isfinite(p.x[i]) || !std::isfinite(p.y[i])) {
      what = "non-finite position";
    } else if (!std::isfinite(p.vx[i]) || !std::isfinite(p.vy[i])) {
      what = "non-finite velocity";
    } else if (!(p.density[i] > 0.0) || !std::isfinite(p.density[i])) {
      what = "non-positive or non-finite density";
    } else if (!(p.pressure[i] > 0.0) || !std::isfinite(p.pressure[i]) || !(p.energy[i] > 0.0)) {
      what = "non-positive or non-finite pressure";
    }
    if (!what) continue;
    std::ostringstream out;
    out.precision(9);
    out << what << " at particle id " << p.id[i] << " (x " << p.x[i] << ", y " << p.y[i]
        << "): density " << p.density[i] << ", pressure " << p.pressure[i] << ", internal energy "
        << p.energy[i] << ", velocity (" << p.vx[i] << ", " << p.vy[i] << ")";
    return out.str();
  }
  return std::nullopt;
}

Totals SphSimulation::totals() const {
  const sph::ParticleArrays& p = solver_->particles();
  const auto frozen = static_cast<std::int8_t>(ParticleRegion::boundary);
  double mass = 0.0, momentum_x = 0.0, momentum_y = 0.0, energy = 0.0;
  const long count = static_cast<long>(solver_->real_count());
#pragma omp parallel for reduction(+ : mass, momentum_x, momentum_y, energy) schedule(static) if(count >= sph::kParallelSimpleLoops)
  for (long ii = 0; ii < count; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    if (p.region[i] == frozen) continue;
    const double m = p.mass[i];
    mass += m;
    momentum_x += m * p.vx[i];
    momentum_y += m * p.vy[i];
    energy += m * (p.energy[i] + 0.5 * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]));
  }
  return {mass, momentum_x, momentum_y, energy};
}

std::optional<ParticleView> SphSimulation::particles() const {
  return sph::particle_view(solver_->particles(), solver_->real_count());
}

std::vector<PlanItem> SphSimulation::plan() const {
  const sph::ParticleArrays& p = solver_->particles();
  const SphParams& s = solver_->params();
  std::size_t frozen = 0;
  for (std::size_t i = 0; i < solver_->real_count(); ++i) {
    frozen += p.region[i] == static_cast<std::int8_t>(ParticleRegion::boundary);
  }
  std::vector<PlanItem> items;
  std::ostringstream particles;
  particles << solver_->real_count() - frozen << " active + " << frozen
            << " frozen boundary particles, lattice spacing " << spacing_ << ", "
            << solver_->ghost_count() << " ghosts";
  items.push_back({"sph particles", particles.str()});
  std::ostringstream scheme;
  scheme << "GSPH (Inutsuka 2002, Puri & Ramachandran 2014), " << sph_kernel_name(s.kernel)
         << " kernel, kernel factor " << s.kernel_factor << ", "
         << (s.riemann == RiemannSolverKind::exact ? "exact" : "HLLC") << " Riemann solver, "
         << "monotonicity " << static_cast<int>(s.monotonicity) << ", "
         << sph_interpolation_name(s.interpolation) << " specific volume, conduction g1 "
         << s.conduction_g1 << " g2 " << s.conduction_g2 << ", CFL " << s.cfl;
  items.push_back({"sph scheme", scheme.str()});
  std::ostringstream memory;
  const double per_particle = 24.0 * 8.0 + 4.0 * 80.0;  // fields plus ~80 neighbour indices
  memory << "about " << per_particle * static_cast<double>(p.size()) / (1024.0 * 1024.0) << " MiB";
  items.push_back({"sph memory", memory.str()});
  if (growth_) {
    const Domain box = current_box();
    std::ostringstream growth;
    growth << "from [" << box.x_min << ", " << box.x_max << "] x [" << box.y_min << ", "
           << box.y_max << "] up to the [domain], when a particle within "
           << scene_.growth.margin_cells << " spacings of an edge moves faster than "
           << scene_.growth.threshold << " x the ambient sound speed";
    items.push_back({"sph growing domain", growth.str()});
  }
  return items;
}

std::vector<std::pair<std::string, double>> SphSimulation::step_phases() const {
  return solver_->stage_times().named("");
}

std::vector<std::pair<std::string, double>> SphSimulation::counters() const {
  const sph::SolverCounters& c = solver_->counters();
  std::vector<std::pair<std::string, double>> list{
      {"sph pair evaluations", static_cast<double>(c.pairs)},
      {"sph reconstructed states reset to particle values",
       static_cast<double>(c.reconstruction_fallbacks)},
      {"sph particles that left the domain", static_cast<double>(c.removed)}};
  if (growth_) list.emplace_back("sph domain growths", static_cast<double>(events_.size()));
  return list;
}

void SphSimulation::restore(const StateSnapshot& snapshot) {
  if (snapshot.grid) throw std::runtime_error("the state has a grid; stand-alone SPH has none");
  if (!snapshot.particles || snapshot.particles->id.empty()) {
    throw std::runtime_error("the state has no particles to restore the SPH from");
  }
  if (snapshot.gamma != solver_->gas().gamma) {
    throw std::runtime_error("the state's gamma " + std::to_string(snapshot.gamma) +
                             " is not the scene's " + std::to_string(solver_->gas().gamma));
  }
  sph::ParticleArrays p = sph::particles_from_snapshot(*snapshot.particles);
  if (growth_) {
    // The box the saved run had grown to: the first of the growth sequence that holds every
    // active particle (the lattice of each growth fills its box; particles that leave it join
    // the frozen rows beyond). Without it the resumed run had its first, small box, and the
    // gas beyond it was taken for leaving.
    auto holds_the_gas = [&](const Domain& box) {
      for (std::size_t k = 0; k < p.size(); ++k) {
        if (p.region[k] == static_cast<std::int8_t>(ParticleRegion::boundary)) continue;
        if (p.x[k] < box.x_min || p.x[k] > box.x_max || p.y[k] < box.y_min ||
            p.y[k] > box.y_max) {
          return false;
        }
      }
      return true;
    };
    while (!holds_the_gas(current_box()) && growth_->grow()) {
    }
    solver_->set_box(solver_box());
  }
  solver_->restore(std::move(p));
}

namespace sph {

ParticleView particle_view(const ParticleArrays& p, std::size_t count) {
  ParticleView v;
  v.count = count;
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

ParticleArrays particles_from_snapshot(const StateSnapshot::Particles& s) {
  const std::size_t n = s.id.size();
  const std::vector<double>* fields[] = {
      &s.position_x, &s.position_y,      &s.velocity_x, &s.velocity_y,      &s.density,
      &s.pressure,   &s.internal_energy, &s.mass,       &s.smoothing_length};
  for (const std::vector<double>* f : fields) {
    if (f->size() != n) throw std::runtime_error("the state's particle arrays are incomplete");
  }
  if (s.region.size() != n) throw std::runtime_error("the state's particle arrays are incomplete");
  ParticleArrays p;
  p.resize(n);
  p.id = s.id;
  p.x = s.position_x, p.y = s.position_y;
  p.vx = s.velocity_x, p.vy = s.velocity_y;
  p.density = s.density, p.pressure = s.pressure;
  p.energy = s.internal_energy;
  p.mass = s.mass;
  p.h = s.smoothing_length;
  p.region = s.region;
  return p;
}

}  // namespace sph
}  // namespace blast
