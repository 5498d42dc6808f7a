// See probe_writer.hpp.
#include "io/probe_writer.hpp"

#include <cmath>
#include <stdexcept>

#include "hybrid/hybrid_probes.hpp"
#include "run/probes.hpp"
#include "sph/particle_probes.hpp"

namespace blast {

std::array<double, 2> ProbeWriter::blast_center(const Scene& scene) {
  if (scene.probes.center) return *scene.probes.center;
  for (const Region& r : scene.regions) {
    if (r.shape == RegionShape::circle) return r.center;
  }
  return {0.5 * (scene.domain.x_min + scene.domain.x_max),
          0.5 * (scene.domain.y_min + scene.domain.y_max)};
}

ProbeWriter::ProbeWriter(const std::filesystem::path& csv_path, const Scene& scene, bool append)
    : path_(csv_path),
      out_(csv_path, append ? std::ios::app : std::ios::trunc),
      center_(blast_center(scene)),
      every_steps_(std::max<long>(1, static_cast<long>(scene.probes.every_steps))),
      append_(append) {
  if (!out_) throw std::runtime_error("cannot write " + csv_path.string());
  out_.precision(17);
}

void ProbeWriter::on_start(const RunView& view) {
  if (append_) {
    last_row_step_ = view.step;  // the row of the restart step is already there
    return;
  }
  out_ << "time,step,dt,dt_limit,wall_seconds,mass,momentum_x,momentum_y,energy,peak_density,"
          "peak_density_radius,shock_radius\n";
}

void ProbeWriter::write_row(const RunView& view) {
  if (view.step == last_row_step_) return;
  last_row_step_ = view.step;
  const Totals totals = view.simulation.totals();
  double peak = 0.0, peak_radius = 0.0, shock = 0.0;
  const auto grid = view.simulation.grid();
  const auto particles = view.simulation.particles();
  if (grid && grid->region && particles && view.scene.method == Method::hybrid) {
    // The hybrid: its particles where SPH is active, its cells elsewhere, sampled on the
    // particle lattice (rings of the particle spacing, as SPH's). Peak: of the rings, as SPH's.
    const int beta = view.scene.hybrid.beta;
    const RadialProfile profile = hybrid::radial_density_profile(*grid, *particles, beta, center_,
                                                                 grid->geometry->dx / beta);
    const PeakDensity p = profile_peak(profile);
    peak = p.density;
    peak_radius = p.radius;
    shock = shock_radius(profile, view.scene.ambient.density);
  } else if (grid) {
    const PeakDensity p = peak_density(*grid->geometry, *grid->conserved, center_);
    peak = p.density;
    peak_radius = p.radius;
    const RadialProfile profile = radial_density_profile(*grid->geometry, *grid->conserved,
                                                         center_, grid->geometry->dx);
    shock = shock_radius(profile, view.scene.ambient.density);
  } else if (particles) {
    // SPH alone: its active particles, in rings of the initial particle spacing (as the grid's
    // rings are one cell), so that the SPH rows are comparable with the FVM's. The peak is the
    // densest ring's mean, not the densest particle: an unsplit particle of the 1 kt charge
    // ([sph] split_mass_ratio = 0) carries 816 times an air particle's mass, and its own kernel
    // gives it 30-40 kg/m^3 wherever the blast has carried it.
    const double spacing = view.scene.sph.particle_spacing.value_or(view.scene.domain.cell_size);
    const RadialProfile profile = sph::radial_density_profile(*particles, center_, spacing);
    const PeakDensity p = profile_peak(profile);
    peak = p.density;
    peak_radius = p.radius;
    shock = shock_radius(profile, view.scene.ambient.density);
  }
  out_ << view.time << ',' << view.step << ',' << view.dt << ',' << to_string(view.limit) << ','
       << view.wall_seconds << ',' << totals.mass << ',' << totals.momentum_x << ','
       << totals.momentum_y << ',' << totals.energy << ',' << peak << ',' << peak_radius << ','
       << shock << '\n';
}

void ProbeWriter::on_step(const RunView& view) {
  if (view.step % every_steps_ == 0) write_row(view);
}

void ProbeWriter::on_output(const RunView& view) {
  write_row(view);
  out_.flush();
}

void ProbeWriter::on_finish(const RunView& view, const RunOutcome&) {
  write_row(view);
  out_.flush();
  if (!out_) throw std::runtime_error("writing " + path_.string() + " failed");
}

}  // namespace blast
