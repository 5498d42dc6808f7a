// See compare_runner.hpp.
#include "compare/compare_runner.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>

#include "compare/csv_table.hpp"
#include "io/run_directory.hpp"
#include "io/state_directory.hpp"
#include "io/state_reader.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_parser.hpp"
#include "scene/section_io.hpp"
#include "scene_run.hpp"
#include "methods/simulation_factory.hpp"

namespace blast::tools {
namespace fs = std::filesystem;
namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool same_time(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(a, b); }

std::string clock_text(double seconds) {
  char text[32];
  const long s = static_cast<long>(seconds + 0.5);
  std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return text;
}

std::string number(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

}  // namespace

fs::path method_run_dir(const fs::path& report, const Scene& scene) {
  return report / "runs" / scene.name;
}

std::string reuse_problem(const Scene& scene, const fs::path& dir,
                          const std::vector<double>& times) {
  if (!fs::is_directory(dir)) return "no run directory";
  if (!fs::is_regular_file(dir / "scene.toml")) return "no scene.toml";
  try {
    Scene copy = parse_scene(read_text(dir / "scene.toml"), (dir / "scene.toml").string());
    copy.source_path = scene.source_path;
    copy.source_text = scene.source_text;
    if (!(copy == scene)) return "its scene.toml differs from the scene this comparison runs";
  } catch (const SceneError& e) {
    return std::string("its scene.toml does not parse: ") + e.what();
  }
  if (read_text(dir / "log.txt").find("status       completed") == std::string::npos) {
    return "log.txt does not say completed";
  }
  try {
    const CsvTable probes = read_csv_table(dir / "probes.csv");
    const std::vector<double> t = probes.numbers("time");
    if (t.empty() || !same_time(t.back(), scene.time.end_time)) {
      return "probes.csv ends before the end time";
    }
  } catch (const std::exception& e) {
    return std::string("probes.csv: ") + e.what();
  }
  std::vector<double> state_times;
  for (const StateFileEntry& f : list_state_files(dir / "states")) {
    try {
      state_times.push_back(read_state_header(f.path).time);
    } catch (const StateFileError&) {
      // a damaged file counts as missing
    }
  }
  for (double t : times) {
    bool found = false;
    for (double s : state_times) found = found || same_time(s, t);
    if (!found) return "no state at t = " + number(t) + " s";
  }
  return {};
}

void write_reference(const fs::path& folder, const Compare& compare,
                     const ReferenceResult& reference) {
  fs::create_directories(folder);
  std::ostringstream summary;
  summary << "time,peak_density,shock_radius,sedov_shock_radius\n";
  const ReferenceCurves& c = reference.curves;
  for (std::size_t k = 0; k < c.time.size(); ++k) {
    summary << number(c.time[k]) << "," << number(c.peak_density[k]) << ","
            << number(c.shock_radius[k]) << "," << number(c.sedov_radius[k]) << "\n";
  }
  write_file_atomically(folder / "summary.csv", summary.str());
  for (std::size_t k = 0; k < reference.profiles.size(); ++k) {
    const RadialProfile1D& p = reference.profiles[k];
    std::ostringstream out;
    out << "radius,density,velocity,pressure\n";
    for (std::size_t i = 0; i < p.radius.size(); ++i) {
      out << number(p.radius[i]) << "," << number(p.density[i]) << "," << number(p.velocity[i])
          << "," << number(p.pressure[i]) << "\n";
    }
    write_file_atomically(folder / ("profile_" + std::to_string(k) + ".csv"), out.str());
  }
  // Last: a reference folder with inputs.txt is complete.
  write_file_atomically(folder / "inputs.txt",
                        reference_inputs(compare) + "steps " + std::to_string(reference.steps) +
                            "\nwall_seconds " + number(reference.wall_seconds) + "\n");
}

ReferenceResult read_reference(const fs::path& folder, const Compare& compare) {
  const std::string inputs = read_text(folder / "inputs.txt");
  const std::string wanted = reference_inputs(compare);
  if (inputs.compare(0, wanted.size(), wanted) != 0) {
    throw std::runtime_error("reference/inputs.txt differs from this comparison's reference");
  }
  ReferenceResult r;
  r.cells = compare.reference_cells;
  r.outer_radius = reference_outer_radius(compare);
  std::istringstream tail(inputs.substr(wanted.size()));
  std::string word;
  while (tail >> word) {
    if (word == "steps") tail >> r.steps;
    if (word == "wall_seconds") tail >> r.wall_seconds;
  }
  const CsvTable summary = read_csv_table(folder / "summary.csv");
  r.curves.time = summary.numbers("time");
  r.curves.peak_density = summary.numbers("peak_density");
  r.curves.shock_radius = summary.numbers("shock_radius");
  r.curves.sedov_radius = summary.numbers("sedov_shock_radius");
  for (std::size_t k = 0; k < compare.times.size(); ++k) {
    const CsvTable p = read_csv_table(folder / ("profile_" + std::to_string(k) + ".csv"));
    r.profiles.push_back(
        {p.numbers("radius"), p.numbers("density"), p.numbers("velocity"), p.numbers("pressure")});
  }
  return r;
}

CompareRuns run_compare(const Compare& compare, const fs::path& report, bool reuse,
                        bool show_progress, std::ostream& progress) {
  CompareRuns runs;
  const std::size_t total = compare.methods.size() + (compare.reference ? 1 : 0);
  std::size_t index = 0;
  for (Method m : compare.methods) {
    MethodRun run;
    run.method = m;
    run.scene = &compare.scenes.at(m);
    run.dir = method_run_dir(report, *run.scene);
    progress << "[" << ++index << "/" << total << "] " << method_name(m) << ": "
             << run.scene->source_path << " -> " << run.dir.string() << "/";
    if (reuse) {
      run.reuse_note = reuse_problem(*run.scene, run.dir, compare.times);
      if (run.reuse_note.empty()) {
        run.reused = true;
        progress << " (reused: a complete run of the same scene)\n";
        runs.methods.push_back(run);
        continue;
      }
      progress << " (not reused: " << run.reuse_note << ")";
    }
    progress << std::endl;
    try {
      // The folder is the comparison's own: a stale state of an earlier run must not remain.
      fs::remove_all(run.dir);
      const RunDirectory dir = RunDirectory::prepare(*run.scene, (report / "runs").string());
      dir.write_scene(*run.scene);
      auto simulation = make_simulation(*run.scene);
      clear_stop_request();
      const RunSummary summary = run_scene_in(*run.scene, dir, *simulation, {}, show_progress);
      if (summary.outcome.interrupted) {
        run.status = "interrupted at t = " + number(summary.time) + " s";
        runs.interrupted = true;
      } else if (!summary.outcome.failure.empty()) {
        run.status = "failed: " + summary.outcome.failure;
      } else if (!summary.outcome.completed) {
        run.status = "stopped at step " + std::to_string(summary.steps) + " (max_steps)";
      }
      progress << "[" << index << "/" << total << "] " << method_name(m) << ": "
               << (run.ok() ? "done" : run.status) << ", " << summary.steps << " steps, "
               << clock_text(summary.wall_seconds) << " wall" << std::endl;
    } catch (const std::exception& e) {
      run.status = std::string("failed: ") + e.what();
      progress << "[" << index << "/" << total << "] " << method_name(m) << ": " << run.status
               << std::endl;
    }
    runs.methods.push_back(run);
    if (runs.interrupted) return runs;
  }
  if (!compare.reference) return runs;
  runs.has_reference = true;
  const fs::path folder = report / "reference";
  progress << "[" << ++index << "/" << total << "] reference: radial solver, "
           << compare.reference_cells << " cells on [0, " << reference_outer_radius(compare)
           << " m] -> " << folder.string() << "/";
  if (reuse) {
    try {
      runs.reference = read_reference(folder, compare);
      runs.reference_reused = true;
      progress << " (reused)\n";
      return runs;
    } catch (const std::exception& e) {
      progress << " (not reused: " << e.what() << ")";
    }
  }
  progress << std::endl;
  double last_print = -1e300;
  runs.reference = run_reference(compare, [&](double t, double wall) {
    if (!show_progress || wall - last_print < 1.0) return;
    last_print = wall;
    const double fraction = t / compare.end_time;
    char line[200];
    std::snprintf(line, sizeof line, "[reference] t = %.6g (%5.1f%%)  elapsed %s  ETA %s\n", t,
                  100.0 * fraction, clock_text(wall).c_str(),
                  clock_text(wall * (1.0 - fraction) / fraction).c_str());
    progress << line << std::flush;
  });
  write_reference(folder, compare, runs.reference);
  progress << "[" << index << "/" << total << "] reference: done, " << runs.reference.steps
           << " steps, " << clock_text(runs.reference.wall_seconds) << " wall" << std::endl;
  return runs;
}

}  // namespace blast::tools
