// See study_report.hpp.
#include "study/study_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "render/atomic_file.hpp"
#include "study/study_analysis.hpp"
#include "study/study_plot.hpp"

namespace blast::tools {
namespace {

std::string number(double v, const char* format = "%.4g") {
  if (!std::isfinite(v)) return "";
  char text[40];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

std::string optional_number(const std::optional<double>& v, bool ok) {
  return ok && v ? number(*v, "%.6g") : "";
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string curve_label(const StudyPoint& p) {
  std::string label(method_name(p.method));
  for (const auto& [key, value] : p.settings) label += " " + key + "=" + value;
  return label;
}

std::vector<std::string> axis_keys(const Study& study) {
  std::vector<std::string> keys;
  for (const auto& a : study.axes) {
    if (std::find(keys.begin(), keys.end(), a.key) == keys.end()) keys.push_back(a.key);
  }
  return keys;
}

std::string setting(const StudyPoint& p, const std::string& key) {
  for (const auto& [k, v] : p.settings) {
    if (k == key) return v;
  }
  return "";
}

}  // namespace

std::vector<StudyCurve> study_curves(const StudyResults& results) {
  std::vector<StudyCurve> curves;
  for (std::size_t k = 0; k < results.points.size(); ++k) {
    const std::string label = curve_label(results.points[k].point);
    auto it = std::find_if(curves.begin(), curves.end(),
                           [&](const StudyCurve& c) { return c.label == label; });
    if (it == curves.end()) it = curves.insert(curves.end(), StudyCurve{label, {}});
    it->members.push_back(k);
  }
  for (auto& c : curves) {
    std::sort(c.members.begin(), c.members.end(), [&](std::size_t a, std::size_t b) {
      return results.points[a].point.resolution > results.points[b].point.resolution;
    });
  }
  return curves;
}

std::string study_csv(const Study& study, const StudyResults& results) {
  std::ostringstream out;
  const auto keys = axis_keys(study);
  out << "method,resolution";
  for (const auto& key : keys) out << "," << key;
  out << ",status,wall_s,cpu_s,peak_rss_mib,steps,cells,particles_max,time,density_l1,"
         "shock_radius_error,profile_l1,shock_radius\n";
  for (const PointResult& r : results.points) {
    const bool ok = r.ok();
    out << method_name(r.point.method) << "," << number(r.point.resolution, "%.9g");
    for (const auto& key : keys) out << "," << csv_field(setting(r.point, key));
    out << "," << csv_field(r.status) << "," << number(r.cost.wall_seconds, "%.4f") << ","
        << number(r.cost.cpu_seconds, "%.4f") << "," << number(r.cost.peak_rss_mib, "%.1f") << ","
        << r.steps << "," << r.cells << "," << r.particles_max << "," << number(r.time, "%.9g")
        << "," << optional_number(r.errors.density_l1, ok) << ","
        << optional_number(r.errors.shock_radius, ok) << ","
        << optional_number(r.errors.profile_l1, ok) << ","
        << (ok && r.errors.shock_radius ? number(r.errors.measured_radius, "%.6g") : "") << "\n";
  }
  return out.str();
}

std::string study_markdown(const Study& study, const StudyResults& results,
                           const std::string& plot_file) {
  std::ostringstream out;
  const auto keys = axis_keys(study);
  const bool blast = study.error != StudyError::density_l1;
  out << "# Study " << study.name << "\n\n";
  if (!study.description.empty()) out << study.description << "\n\n";
  out << "- study file: `" << study.source_path << "`, base scene: `" << study.scene_path
      << "`\n";
  if (!study.overrides.empty()) {
    out << "- set for every point:";
    for (const auto& o : study.overrides) out << " `" << o << "`";
    out << "\n";
  }
  out << "- errors against: " << (results.answer_name.empty() ? "-" : results.answer_name);
  if (results.answer_wall_seconds > 0.0) {
    out << " (computed in " << number(results.answer_wall_seconds, "%.3g") << " s, not counted)";
  }
  out << "\n- plotted and fitted error: `" << study_error_name(study.error) << "`";
  out << (blast ? " (shock radius: |R - R_ref| / R_ref of the radius of peak azimuthal-mean "
                  "density; profile: mean |rho - rho_ref(r)| / rho_0 over r < 1.2 R_ref)\n"
                : " (mean |rho - rho_exact| over the tube)\n");
  out << "- cost: wall and CPU seconds of set-up + run (" << study.threads
      << " OpenMP thread" << (study.threads == 1 ? "" : "s") << ", fastest of " << study.repeats
      << " run" << (study.repeats == 1 ? "" : "s") << "), peak resident memory of the process during the point, cells of the "
         "grid, most particles alive at once\n";
  out << "- resolution: [domain] cell_size (SPH: the particle spacing; hybrid: the FVM cells, "
         "particles at cell_size / beta)\n\n";

  out << "| method | resolution |";
  for (const auto& k : keys) out << " " << k << " |";
  out << " status | wall s | CPU s | peak MiB | steps | cells | particles | "
      << (blast ? "shock radius error | profile L1 |" : "density L1 |") << "\n|---|---|";
  for (std::size_t k = 0; k < keys.size(); ++k) out << "---|";
  out << "---|---|---|---|---|---|---|" << (blast ? "---|---|" : "---|") << "\n";
  for (const PointResult& r : results.points) {
    const bool ok = r.ok();
    std::string status = r.status;
    if (status.size() > 60) status = status.substr(0, 57) + "...";
    out << "| " << method_name(r.point.method) << " | " << number(r.point.resolution, "%.6g")
        << " |";
    for (const auto& k : keys) out << " " << setting(r.point, k) << " |";
    out << " " << status << " | " << number(r.cost.wall_seconds, "%.3g") << " | "
        << number(r.cost.cpu_seconds, "%.3g") << " | " << number(r.cost.peak_rss_mib, "%.0f")
        << " | " << r.steps << " | " << r.cells << " | " << r.particles_max << " | ";
    if (blast) {
      out << optional_number(r.errors.shock_radius, ok) << " | "
          << optional_number(r.errors.profile_l1, ok) << " |\n";
    } else {
      out << optional_number(r.errors.density_l1, ok) << " |\n";
    }
  }

  out << "\n## Measured convergence order\n\n"
      << "Least-squares slope p of log(error) against log(resolution), error ~ dx^p, over the "
         "points that completed.\n\n| curve | points | "
      << (blast ? "p (profile L1) | p (shock radius) |" : "p (density L1) |") << "\n|---|---|"
      << (blast ? "---|---|" : "---|") << "\n";
  for (const StudyCurve& c : study_curves(results)) {
    auto fit_of = [&](StudyError which) {
      std::vector<double> dx, e;
      for (std::size_t k : c.members) {
        dx.push_back(results.points[k].point.resolution);
        e.push_back(results.points[k].error(which));
      }
      return fit_convergence(dx, e);
    };
    auto text = [](const std::optional<ConvergenceFit>& f) {
      return f ? number(f->order, "%.2f") : std::string("- (fewer than 2 points)");
    };
    const auto main_fit = fit_of(blast ? StudyError::profile_l1 : StudyError::density_l1);
    out << "| " << c.label << " | " << (main_fit ? main_fit->points : 0) << " | "
        << text(main_fit) << " |";
    if (blast) out << " " << text(fit_of(StudyError::shock_radius)) << " |";
    out << "\n";
  }

  std::vector<double> cost, error;
  for (const auto& r : results.points) {
    cost.push_back(r.plotted_cost(study));
    error.push_back(r.error(study.error));
  }
  const std::string cost_name = study.plot_cpu_time ? "CPU time" : "wall time";
  out << "\n## Pareto front (error against " << cost_name
      << ")\n\nThe points that no other point beats in both " << cost_name << " and `"
      << study_error_name(study.error) << "`, cheapest first:\n\n";
  for (std::size_t k : pareto_front(cost, error)) {
    const auto& r = results.points[k];
    out << "- " << r.point.label << ": " << number(cost[k], "%.3g") << " s, "
        << number(error[k], "%.3g") << "\n";
  }

  // A hybrid that never flagged a cell ran as the FVM: say so, its points are not the coupling's.
  for (const StudyCurve& c : study_curves(results)) {
    const auto& first = results.points[c.members.front()].point;
    if (first.method != Method::hybrid) continue;
    bool any_ok = false, any_particles = false;
    for (std::size_t k : c.members) {
      any_ok = any_ok || results.points[k].ok();
      any_particles = any_particles || results.points[k].particles_max > 0;
    }
    if (any_ok && !any_particles) {
      out << "\n**Note:** `" << c.label << "` never flagged a cell (no particle at any point): "
          << "those points are FVM runs with the hybrid's bookkeeping, not the coupling. Lower "
             "the [hybrid] thresholds (an [[axis]]) to exercise it.\n";
    }
  }

  std::vector<const PointResult*> failed;
  for (const auto& r : results.points) {
    if (!r.ok()) failed.push_back(&r);
  }
  if (!failed.empty() || results.interrupted) {
    out << "\n## Points that did not complete\n\n";
    for (const auto* r : failed) out << "- " << r->point.label << ": " << r->status << "\n";
    if (results.interrupted) out << "- the study was interrupted: later points did not run\n";
  }
  out << "\n![error against " << cost_name << "](" << plot_file << ")\n";
  return out.str();
}

void write_study(const std::filesystem::path& directory, const Study& study,
                 const StudyResults& results) {
  std::filesystem::create_directories(directory);
  render::write_file_atomically(directory / "study.csv", study_csv(study, results));
  render::write_file_atomically(directory / "study.md", study_markdown(study, results, "study.png"));
  write_study_plot(directory / "study.png", study, results);
}

}  // namespace blast::tools
