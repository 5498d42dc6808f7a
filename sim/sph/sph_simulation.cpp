// See sph_simulation.hpp.
#include "sph/sph_simulation.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sph/lattice.hpp"

namespace blast {

sph::Box sph_box(const Scene& scene) {
  const Domain& d = scene.domain;
  return {d.x_min, d.x_max, d.y_min, d.y_max, d.boundary};
}

SphSimulation::SphSimulation(const Scene& scene)
    : spacing_(sph::particle_spacing(scene)),
      solver_(sph::make_lattice(scene), sph_box(scene), IdealGas{scene.gamma}, scene.sph) {}

std::optional<std::string> SphSimulation::health_problem() const {
  const sph::ParticleArrays& p = solver_.particles();
  for (std::size_t i = 0; i < solver_.real_count(); ++i) {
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
  const sph::ParticleArrays& p = solver_.particles();
  const auto frozen = static_cast<std::int8_t>(ParticleRegion::boundary);
  double mass = 0.0, momentum_x = 0.0, momentum_y = 0.0, energy = 0.0;
  const long count = static_cast<long>(solver_.real_count());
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
  const sph::ParticleArrays& p = solver_.particles();
  ParticleView v;
  v.count = solver_.real_count();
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

std::vector<PlanItem> SphSimulation::plan() const {
  const sph::ParticleArrays& p = solver_.particles();
  const SphParams& s = solver_.params();
  std::size_t frozen = 0;
  for (std::size_t i = 0; i < solver_.real_count(); ++i) {
    frozen += p.region[i] == static_cast<std::int8_t>(ParticleRegion::boundary);
  }
  std::vector<PlanItem> items;
  std::ostringstream particles;
  particles << solver_.real_count() - frozen << " active + " << frozen
            << " frozen boundary particles, lattice spacing " << spacing_ << ", "
            << solver_.ghost_count() << " ghosts";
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
  return items;
}

std::vector<std::pair<std::string, double>> SphSimulation::counters() const {
  const sph::SolverCounters& c = solver_.counters();
  return {{"sph pair evaluations", static_cast<double>(c.pairs)},
          {"sph reconstructed states reset to particle values",
           static_cast<double>(c.reconstruction_fallbacks)},
          {"sph particles that left the domain", static_cast<double>(c.removed)}};
}

void SphSimulation::restore(const StateSnapshot& snapshot) {
  if (snapshot.grid) throw std::runtime_error("the state has a grid; stand-alone SPH has none");
  if (!snapshot.particles || snapshot.particles->id.empty()) {
    throw std::runtime_error("the state has no particles to restore the SPH from");
  }
  if (snapshot.gamma != solver_.gas().gamma) {
    throw std::runtime_error("the state's gamma " + std::to_string(snapshot.gamma) +
                             " is not the scene's " + std::to_string(solver_.gas().gamma));
  }
  const StateSnapshot::Particles& s = *snapshot.particles;
  const std::size_t n = s.id.size();
  const std::vector<double>* fields[] = {
      &s.position_x, &s.position_y,      &s.velocity_x, &s.velocity_y,      &s.density,
      &s.pressure,   &s.internal_energy, &s.mass,       &s.smoothing_length};
  for (const std::vector<double>* f : fields) {
    if (f->size() != n) throw std::runtime_error("the state's particle arrays are incomplete");
  }
  if (s.region.size() != n) throw std::runtime_error("the state's particle arrays are incomplete");
  sph::ParticleArrays p;
  p.resize(n);
  p.id = s.id;
  p.x = s.position_x, p.y = s.position_y;
  p.vx = s.velocity_x, p.vy = s.velocity_y;
  p.density = s.density, p.pressure = s.pressure;
  p.energy = s.internal_energy;
  p.mass = s.mass;
  p.h = s.smoothing_length;
  p.region = s.region;
  solver_.restore(std::move(p));
}

}  // namespace blast
