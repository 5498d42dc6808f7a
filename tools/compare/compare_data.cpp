// See compare_data.hpp.
#include "compare/compare_data.hpp"

#include <algorithm>
#include <cmath>

#include "compare/csv_table.hpp"
#include "io/saved_state.hpp"
#include "io/state_directory.hpp"
#include "io/state_reader.hpp"
#include "render/lineout/lineout_sampler.hpp"
#include "study/accuracy.hpp"

namespace blast::tools {
namespace fs = std::filesystem;
namespace {

bool same_time(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(a, b); }

TimeSeries series(const std::vector<double>& t, const std::vector<double>& v) {
  TimeSeries s;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!std::isfinite(t[k]) || !std::isfinite(v[k])) continue;
    if (!s.time.empty() && t[k] <= s.time.back()) continue;  // a resumed run's repeated row
    s.time.push_back(t[k]);
    s.value.push_back(v[k]);
  }
  return s;
}

/// The state of `dir` at `time`, if one was written there.
std::optional<fs::path> state_at(const fs::path& dir, double time) {
  for (const StateFileEntry& f : list_state_files(dir / "states")) {
    try {
      if (same_time(read_state_header(f.path).time, time)) return f.path;
    } catch (const StateFileError&) {
      // unreadable: not this one
    }
  }
  return std::nullopt;
}

void add_method_lineouts(const MethodRun& run, const Compare& compare, LineoutAt& at) {
  const Scene& scene = *run.scene;
  const std::string name(method_name(run.method));
  const auto path = state_at(run.dir, at.time);
  if (!path) {
    at.missing.push_back(name);
    return;
  }
  const SavedState saved(read_state_file(*path), scene.domain, scene.fvm.ghost_cells);
  const std::array<double, 2> c = blast_charge_center(scene);
  Lineout line;
  line.start = c;
  line.end = {c[0] + at.length, c[1]};
  line.reference = false;
  line.particle_distance = compare.lineout_band * particle_spacing_of(scene);
  const auto grid = saved.grid();
  const auto particles = saved.particles();
  const render::LineoutData data = render::sample_lineout(
      line, scene, grid ? &*grid : nullptr, saved.gas(), particles ? &*particles : nullptr,
      at.time);
  if (!data.fvm.empty()) {
    LineoutCurve curve{name, false, true, data.fvm.distance, data.fvm.value};
    at.curves.push_back(std::move(curve));
  }
  if (!data.sph.empty()) {
    LineoutCurve curve{run.method == Method::hybrid ? name + "-particles" : name, true, false,
                       data.sph.distance, data.sph.value};
    at.curves.push_back(std::move(curve));
  }
}

}  // namespace

double particle_spacing_of(const Scene& scene) {
  switch (scene.method) {
    case Method::sph:
      return scene.sph.particle_spacing.value_or(scene.domain.cell_size);
    case Method::hybrid:
      return scene.domain.cell_size / scene.hybrid.beta;
    case Method::fvm:
      break;
  }
  return scene.domain.cell_size;
}

CompareData load_compare_data(const Compare& compare, const CompareRuns& runs) {
  CompareData data;
  for (const MethodRun& run : runs.methods) {
    if (!run.ok()) continue;
    const fs::path probes_path = run.dir / "probes.csv";
    CsvTable probes;
    try {
      probes = read_csv_table(probes_path);
      MethodData m;
      m.run = &run;
      const auto time = probes.numbers("time");
      m.wall = series(time, probes.numbers("wall_seconds"));
      m.peak_density = series(time, probes.numbers("peak_density"));
      m.shock_radius = series(time, probes.numbers("shock_radius"));
      const auto steps = probes.numbers("step");
      m.steps = steps.empty() ? 0 : static_cast<long>(steps.back());
      data.methods.push_back(std::move(m));
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(probes_path.string() + ": " + e.what());
    }
  }
  if (runs.has_reference) {
    const ReferenceCurves& c = runs.reference.curves;
    data.reference_peak = series(c.time, c.peak_density);
    data.reference_shock = series(c.time, c.shock_radius);
    data.sedov_shock = series(c.time, c.sedov_radius);
  }
  for (std::size_t k = 0; k < compare.times.size(); ++k) {
    LineoutAt at;
    at.time = compare.times[k];
    double largest = value_at(data.reference_shock, at.time);
    if (!std::isfinite(largest)) largest = 0.0;
    for (const MethodData& m : data.methods) {
      const double r = value_at(m.shock_radius, at.time);
      if (std::isfinite(r)) largest = std::max(largest, r);
    }
    at.length = compare.lineout_length.value_or(largest > 0.0 ? 1.3 * largest : 1.0);
    for (const MethodData& m : data.methods) add_method_lineouts(*m.run, compare, at);
    if (runs.has_reference && k < runs.reference.profiles.size()) {
      const RadialProfile1D& p = runs.reference.profiles[k];
      LineoutCurve ref{k_reference_name, false, false, {}, {}};
      for (std::size_t i = 0; i < p.radius.size() && p.radius[i] <= at.length; ++i) {
        ref.radius.push_back(p.radius[i]);
        ref.density.push_back(p.density[i]);
      }
      at.curves.push_back(std::move(ref));
      LineoutCurve sedov{"sedov-taylor", false, false, {}, {}};
      constexpr int n = 400;
      for (int i = 0; i <= n; ++i) sedov.radius.push_back(at.length * i / n);
      sedov.density = sedov_density_of(reference_scene(compare), at.time, sedov.radius);
      if (!sedov.density.empty()) at.curves.push_back(std::move(sedov));
    }
    data.lineouts.push_back(std::move(at));
  }
  return data;
}

}  // namespace blast::tools
