// See resume.hpp.
#include "resume.hpp"

#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "io/run_directory.hpp"
#include "io/state_directory.hpp"

namespace blast::tools {
namespace {

/// Keeps the header and the rows of probes.csv whose step (2nd column) is at most `step`.
void trim_probes(const std::filesystem::path& csv, long step) {
  std::ifstream in(csv);
  if (!in) return;
  std::string line, kept;
  bool header = true;
  while (std::getline(in, line)) {
    if (!header) {
      const std::size_t comma = line.find(',');
      if (comma == std::string::npos) continue;  // a half-written last row of a killed run
      long row_step = 0;
      try {
        row_step = std::stol(line.substr(comma + 1));
      } catch (const std::exception&) {
        continue;
      }
      if (row_step > step) continue;
    }
    header = false;
    kept += line + '\n';
  }
  in.close();
  write_file_atomically(csv, kept);
}

}  // namespace

std::filesystem::path normal_run_dir(const std::filesystem::path& run_dir) {
  std::filesystem::path dir = run_dir.lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();
  return dir;
}

std::filesystem::path resume_scene_path(const std::filesystem::path& run_dir) {
  return normal_run_dir(run_dir) / "scene.toml";
}

std::string resume_output_root(const std::filesystem::path& run_dir, const Scene& scene) {
  const std::filesystem::path dir = normal_run_dir(run_dir);
  if (dir.filename() != scene.name) {
    throw std::runtime_error("the run directory " + dir.string() +
                             " is not named after its scene '" + scene.name +
                             "' (runs/<scene-name>/)");
  }
  return dir.has_parent_path() ? dir.parent_path().string() : std::string(".");
}

ResumePoint resume_run(const std::filesystem::path& run_dir, const Scene& scene,
                       Simulation& simulation, std::ostream& notes) {
  const std::filesystem::path dir = normal_run_dir(run_dir);
  NewestState newest = find_newest_state(dir / "states");
  for (const std::string& skipped : newest.skipped) notes << "skipped " << skipped << "\n";
  const LoadedState& state = newest.state;
  if (!state.metadata.scene_name.empty() && state.metadata.scene_name != scene.name) {
    throw std::runtime_error(newest.path.string() + " belongs to scene '" +
                             state.metadata.scene_name + "', not '" + scene.name + "'");
  }
  if (state.metadata.scene_text != scene.source_text) {
    notes << "note: the scene differs from the one that wrote " << newest.path.string()
          << "; the result will not be bit-identical to an uninterrupted run\n";
  }
  try {
    simulation.restore(state.snapshot);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot resume from " + newest.path.string() + ": " + e.what());
  }
  const long step = state.snapshot.step;
  trim_probes(dir / "probes.csv", step);
  std::error_code ignored;
  std::filesystem::copy_file(dir / "log.txt", dir / ("log.before-" + std::to_string(step) + ".txt"),
                             std::filesystem::copy_options::overwrite_existing, ignored);
  notes << "resuming " << scene.name << " from " << newest.path.string() << " (step " << step
        << ", time " << state.snapshot.time << ")\n";
  return {newest.path, RunStart{state.snapshot.time, step, state.snapshot.growth_reference_dt}};
}

}  // namespace blast::tools
