// See compare_report.hpp.
#include "compare/compare_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "compare/compare_plots.hpp"
#include "compare/compare_reference.hpp"
#include "io/run_directory.hpp"

namespace blast::tools {
namespace {

std::string number(double v, const char* format = "%.10g") {
  if (!std::isfinite(v)) return "";
  char text[48];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

std::string or_dash(const std::string& s) { return s.empty() ? "-" : s; }

std::string micro(double t) { return number(t * 1e6, "%.6g"); }

const MethodData* find(const CompareData& data, Method m) {
  for (const MethodData& d : data.methods) {
    if (d.run->method == m) return &d;
  }
  return nullptr;
}

double ratio(const CompareData& data, Method slow, Method fast, double t) {
  const MethodData* s = find(data, slow);
  const MethodData* f = find(data, fast);
  return s && f ? speed_up(s->wall, f->wall, t) : NAN;
}

std::string percent(double e) { return std::isfinite(e) ? number(100.0 * e, "%+.2f") + " %" : ""; }

bool shock_gone(const MethodData& m, double t) {
  return shock_left_domain(t, value_at(m.shock_radius, t));
}

}  // namespace

std::string lineout_stem(std::size_t k, double time) {
  return "lineout_" + std::to_string(k) + "_" + micro(time) + "us";
}

std::string runtime_csv(const CompareData& data) {
  std::ostringstream out;
  out << "method,time,wall_seconds\n";
  for (const MethodData& m : data.methods) {
    for (std::size_t k = 0; k < m.wall.time.size(); ++k) {
      out << method_name(m.run->method) << "," << number(m.wall.time[k], "%.17g") << ","
          << number(m.wall.value[k], "%.17g") << "\n";
    }
  }
  return out.str();
}

std::string speedup_csv(const Compare& compare, const CompareData& data) {
  std::ostringstream out;
  out << "time,hybrid_over_sph,fvm_over_sph,hybrid_over_fvm\n";
  for (double t : sample_times(compare.end_time, compare.curve_samples, compare.times)) {
    out << number(t, "%.17g") << "," << number(ratio(data, Method::sph, Method::hybrid, t))
        << "," << number(ratio(data, Method::sph, Method::fvm, t)) << ","
        << number(ratio(data, Method::fvm, Method::hybrid, t)) << "\n";
  }
  return out.str();
}

std::string errors_csv(const Compare& compare, const CompareData& data) {
  std::ostringstream out;
  out << "time,method,shock_radius,reference_shock_radius,shock_radius_error,peak_density,"
         "reference_peak_density,peak_density_error,sedov_shock_radius\n";
  for (double t : compare.times) {
    const double ref_r = value_at(data.reference_shock, t);
    const double ref_p = value_at(data.reference_peak, t);
    for (const MethodData& m : data.methods) {
      const double r = value_at(m.shock_radius, t), p = value_at(m.peak_density, t);
      const bool gone = shock_left_domain(t, r);  // errors left empty
      out << number(t, "%.17g") << "," << method_name(m.run->method) << "," << number(r) << ","
          << number(ref_r) << "," << (gone ? "" : number(relative_error(r, ref_r))) << ","
          << number(p) << "," << number(ref_p) << ","
          << (gone ? "" : number(relative_error(p, ref_p))) << ","
          << number(value_at(data.sedov_shock, t)) << "\n";
    }
  }
  return out.str();
}

namespace {

void curve_csv(std::ostringstream& out, const std::string& name, const TimeSeries& s) {
  for (std::size_t k = 0; k < s.time.size(); ++k) {
    out << name << "," << number(s.time[k], "%.17g") << "," << number(s.value[k], "%.17g")
        << "\n";
  }
}

std::string curves_csv(const Compare& compare, const CompareData& data, bool peak) {
  std::ostringstream out;
  out << "series,time," << (peak ? "peak_density" : "shock_radius") << "\n";
  for (const MethodData& m : data.methods) {
    curve_csv(out, std::string(method_name(m.run->method)), peak ? m.peak_density : m.shock_radius);
  }
  curve_csv(out, k_reference_name, peak ? data.reference_peak : data.reference_shock);
  if (!data.sedov_shock.empty()) {
    TimeSeries sedov = data.sedov_shock;
    if (peak) {
      // The strong-shock density (gamma + 1) / (gamma - 1) rho_0 right behind the front.
      const Scene& s = reference_scene(compare);
      for (double& v : sedov.value) v = (s.gamma + 1.0) / (s.gamma - 1.0) * s.ambient.density;
    }
    curve_csv(out, "sedov-taylor", sedov);
  }
  return out.str();
}

std::string lineout_csv(const LineoutAt& at) {
  std::ostringstream out;
  out << "series,radius,density\n";
  for (const LineoutCurve& c : at.curves) {
    for (std::size_t k = 0; k < c.radius.size(); ++k) {
      out << c.series << "," << number(c.radius[k], "%.10g") << ","
          << number(c.density[k], "%.10g") << "\n";
    }
  }
  return out.str();
}

}  // namespace

std::string report_markdown(const Compare& compare, const CompareRuns& runs,
                            const CompareData& data) {
  std::ostringstream out;
  out << "# Comparison " << compare.name << "\n\n";
  if (!compare.description.empty()) out << compare.description << "\n\n";
  out << "- compare file: `" << compare.source_path << "`; end time " << micro(compare.end_time)
      << " µs; report times (µs):";
  for (double t : compare.times) out << " " << micro(t);
  out << "\n";
  for (const MethodRun& r : runs.methods) {
    out << "- " << method_name(r.method) << ": `" << r.scene->source_path << "` -> `"
        << r.dir.string() << "/`" << (r.reused ? " (reused)" : "")
        << (r.ok() ? "" : " — **" + r.status + "**") << "\n";
    const auto& overrides = compare.scene_overrides.at(r.method);
    out << "  - overrides:";
    for (const auto& o : overrides) out << " `" << o << "`";
    out << "\n  - " << r.scene->domain.cell_size << " m cells";
    if (r.method != Method::fvm) out << ", particles at " << particle_spacing_of(*r.scene) << " m";
    out << "\n";
  }
  if (runs.has_reference) {
    const ReferenceResult& ref = runs.reference;
    out << "- reference: the 1D radial (cylindrical) finite-volume solver, " << ref.cells
        << " cells on [0, " << number(ref.outer_radius, "%.4g") << " m] ("
        << number(1e3 * ref.outer_radius / ref.cells, "%.3g") << " mm), " << ref.steps
        << " steps, " << number(ref.wall_seconds, "%.3g") << " s wall (not counted)"
        << (runs.reference_reused ? " (reused)" : "") << "\n";
  }
  out << "\n## Wall time\n\nWall seconds of the run loop when the simulation reached each time "
         "(`wall_seconds` of probes.csv; set-up not counted).\n\n| method | steps |";
  for (double t : compare.times) out << " " << micro(t) << " µs |";
  out << "\n|---|---|";
  for (std::size_t k = 0; k < compare.times.size(); ++k) out << "---|";
  out << "\n";
  for (const MethodData& m : data.methods) {
    out << "| " << method_name(m.run->method) << " | " << m.steps << " |";
    for (double t : compare.times) out << " " << or_dash(number(value_at(m.wall, t), "%.4g")) << " |";
    out << "\n";
  }
  out << "\n## Speed-up\n\nRatio of wall times at equal simulated time (paper Fig. 7; at 1 ms the "
         "paper reports 22.3x hybrid over SPH and 11.3x hybrid over FVM for 1 kt, 20.9x and "
         "14.7x for 10 kt).\n\n| time µs | hybrid over SPH | FVM over SPH | hybrid over FVM |\n"
         "|---|---|---|---|\n";
  for (double t : compare.times) {
    out << "| " << micro(t) << " | "
        << or_dash(number(ratio(data, Method::sph, Method::hybrid, t), "%.3g")) << " | "
        << or_dash(number(ratio(data, Method::sph, Method::fvm, t), "%.3g")) << " | "
        << or_dash(number(ratio(data, Method::fvm, Method::hybrid, t), "%.3g")) << " |\n";
  }
  for (bool peak : {false, true}) {
    out << (peak ? "\n## Peak density\n\nThe largest density (kg/m³) of the FVM's cells; of SPH "
                   "and the hybrid the densest ring of the azimuthal mean (one particle spacing; "
                   "the hybrid's particles where SPH is active, its cells elsewhere), since an "
                   "unsplit charge particle keeps 30-40 kg/m³; against the largest of the "
                   "reference profile; error relative to the reference.\n\n| time µs | reference | Sedov-Taylor |"
                 : "\n## Shock radius\n\nRadius (m) of the peak of the azimuthal-mean density "
                   "(probes.csv: rings of one cell, SPH of one particle spacing) against the "
                   "radius of the reference's density maximum; error relative to the reference."
                   "\n\n| time µs | reference | Sedov-Taylor |");
    for (const MethodData& m : data.methods) out << " " << method_name(m.run->method) << " | error |";
    out << "\n|---|---|---|";
    for (std::size_t k = 0; k < data.methods.size(); ++k) out << "---|---|";
    out << "\n";
    const Scene* base = compare.scenes.empty() ? nullptr : &reference_scene(compare);
    for (double t : compare.times) {
      const double ref = value_at(peak ? data.reference_peak : data.reference_shock, t);
      const double sedov =
          peak ? (base ? (base->gamma + 1.0) / (base->gamma - 1.0) * base->ambient.density : NAN)
               : value_at(data.sedov_shock, t);
      out << "| " << micro(t) << " | " << or_dash(number(ref, "%.4g")) << " | "
          << or_dash(number(sedov, "%.4g")) << " |";
      for (const MethodData& m : data.methods) {
        const double v = value_at(peak ? m.peak_density : m.shock_radius, t);
        if (shock_gone(m, t)) {
          out << " " << (peak ? or_dash(number(v, "%.4g")) : std::string("-"))
              << " | shock left the domain |";
          continue;
        }
        out << " " << or_dash(number(v, "%.4g")) << " | " << or_dash(percent(relative_error(v, ref)))
            << " |";
      }
      out << "\n";
    }
  }
  if (runs.has_reference && !compare.scenes.empty()) {
    const Scene& s = reference_scene(compare);
    const Region* charge = nullptr;
    for (const Region& r : s.regions) {
      if (r.shape == RegionShape::circle && !charge) charge = &r;
    }
    out << "\n## Sedov-Taylor against the radial reference\n\n";
    if (charge) {
      // The radius at which the swept-up air weighs as much as the charge: below it the blast
      // is driven by a heavy piston, not a point release of energy.
      const double mass_radius = charge->radius * std::sqrt(charge->state.density / s.ambient.density);
      out << "The Sedov-Taylor solution releases the charge's energy at a point with no mass; "
             "the charge here holds "
          << number(charge->state.density / s.ambient.density, "%.3g")
          << " times the ambient density, and the air swept up weighs as much as the charge only "
             "at R = r_c sqrt(rho_c / rho_0) = "
          << number(mass_radius, "%.3g")
          << " m. Before that the flow is not self-similar: the shock radius of the radial "
             "reference differs from Sedov-Taylor by";
      for (std::size_t k = 0; k < compare.times.size(); ++k) {
        const double t = compare.times[k];
        out << (k ? (k + 1 == compare.times.size() ? " and " : ", ") : " ")
            << or_dash(percent(relative_error(value_at(data.reference_shock, t),
                                              value_at(data.sedov_shock, t))))
            << " at " << micro(t) << " µs";
      }
      out << " (reference over Sedov-Taylor). Behind a Sedov-Taylor front the density is the "
             "strong-shock value (gamma + 1) / (gamma - 1) rho_0 = "
          << number((s.gamma + 1.0) / (s.gamma - 1.0) * s.ambient.density, "%.4g")
          << " kg/m³; the reference's peak is "
          << or_dash(number(value_at(data.reference_peak, compare.times.front()), "%.4g"))
          << " kg/m³ at " << micro(compare.times.front()) << " µs and "
          << or_dash(number(value_at(data.reference_peak, compare.times.back()), "%.4g"))
          << " kg/m³ at " << micro(compare.times.back()) << " µs.\n";
    }
  }
  out << "\n## Figures\n\n![wall time](runtime.png)\n\n![speed-up](speedup.png)\n\n"
         "![shock radius](shock_radius.png)\n\n![peak density](peak_density.png)\n\n";
  for (std::size_t k = 0; k < data.lineouts.size(); ++k) {
    const LineoutAt& at = data.lineouts[k];
    out << "![density at " << micro(at.time) << " µs](" << lineout_stem(k, at.time) << ".png)";
    if (!at.missing.empty()) {
      out << " (no state:";
      for (const auto& m : at.missing) out << " " << m;
      out << ")";
    }
    out << "\n\n";
  }
  out << "Every figure has its CSV beside it (same name); errors.csv holds the error tables.\n";
  std::vector<const MethodRun*> failed;
  for (const MethodRun& r : runs.methods) {
    if (!r.ok()) failed.push_back(&r);
  }
  if (!failed.empty() || runs.interrupted) {
    out << "\n## Runs that did not complete\n\n";
    for (const MethodRun* r : failed) out << "- " << method_name(r->method) << ": " << r->status << "\n";
    if (runs.interrupted) out << "- the comparison was interrupted: later methods did not run\n";
  }
  return out.str();
}

void write_compare_report(const std::filesystem::path& folder, const Compare& compare,
                          const CompareRuns& runs, const CompareData& data) {
  write_file_atomically(folder / "runtime.csv", runtime_csv(data));
  write_runtime_plot(folder / "runtime.png", compare, data);
  write_file_atomically(folder / "speedup.csv", speedup_csv(compare, data));
  write_speedup_plot(folder / "speedup.png", compare, data);
  write_file_atomically(folder / "peak_density.csv", curves_csv(compare, data, true));
  write_curve_plot(folder / "peak_density.png", compare, data, true);
  write_file_atomically(folder / "shock_radius.csv", curves_csv(compare, data, false));
  write_curve_plot(folder / "shock_radius.png", compare, data, false);
  for (std::size_t k = 0; k < data.lineouts.size(); ++k) {
    const std::string stem = lineout_stem(k, data.lineouts[k].time);
    write_file_atomically(folder / (stem + ".csv"), lineout_csv(data.lineouts[k]));
    write_lineout_plot(folder / (stem + ".png"), compare, data.lineouts[k]);
  }
  write_file_atomically(folder / "errors.csv", errors_csv(compare, data));
  write_file_atomically(folder / "report.md", report_markdown(compare, runs, data));
}

}  // namespace blast::tools
