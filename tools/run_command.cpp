// `blast run SCENE`: parse and validate the scene, assemble only the modules and observers it
// asks for, prepare the run directory (or just print the plan), and run.
#include <csignal>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "methods/simulation_factory.hpp"
#include "io/run_directory.hpp"
#include "resume.hpp"
#include "run/fvm_simulation.hpp"
#include "run/run_loop.hpp"
#include "scene_run.hpp"
#include "scene/scene_error.hpp"
#include "scene/render_params.hpp"
#include "scene/scene_parser.hpp"

namespace blast::tools {
namespace {

struct RunOptions {
  std::string scene_path;
  std::vector<std::string> overrides;
  std::string output_root;
  bool plan_only = false;
  bool quiet = false;
  std::string resume_dir;  ///< --resume RUN_DIR: continue from its newest state
};

std::string describe_outputs(const Scene& scene, const std::filesystem::path& dir,
                             const TimeControl& time_control) {
  std::ostringstream out;
  out << "run directory " << dir.string() << "/\n"
      << "  scene.toml, scene.resolved.toml, log.txt\n";
  if (scene.probes.enabled) {
    out << "  probes.csv (every " << scene.probes.every_steps << " steps and at outputs)\n";
  }
  if (scene.states.enabled) {
    out << "  states/state_<step>.h5 and states.xdmf (";
    if (scene.states.every_outputs > 1) {
      out << "one every " << scene.states.every_outputs << " outputs";
    } else {
      out << "at every output";
    }
    out << ", the listed output times and the end)\n";
  }
  if (scene.render.frames) {
    out << "  frames/" << render_field_name(scene.render.field) << "_<step>.png ("
        << scene.render.width << " x " << scene.render.height << ", at every output)\n";
  }
  for (const Lineout& l : scene.lineouts) {
    out << "  lineouts/" << l.name << "_<step>.png and .csv (" << render_field_name(l.field)
        << " from (" << l.start[0] << ", " << l.start[1] << ") to (" << l.end[0] << ", "
        << l.end[1] << "), at every output)\n";
  }
  if (scene.timestep.rule == TimestepRule::paper) {
    out << "time step     Eq. 25: at most " << scene.timestep.dt_initial << " s x n^2 on step n "
        << "until " << scene.timestep.schedule_end << " s, then CFL\n";
  }
  if (scene.domain.symmetry == DomainSymmetry::quadrant) {
    out << "symmetry      quadrant: x >= " << 0.5 * (scene.domain.x_min + scene.domain.x_max)
        << ", y >= " << 0.5 * (scene.domain.y_min + scene.domain.y_max)
        << " with mirror walls on the inner sides\n";
  }
  const auto& times = time_control.schedule().times();
  out << "output times  " << times.size() << " (";
  for (std::size_t k = 0; k < times.size() && k < 6; ++k) out << (k ? ", " : "") << times[k];
  if (times.size() > 6) out << ", ...";
  out << ")\n";
  return out.str();
}

int run(const RunOptions& options) {
  const bool resuming = !options.resume_dir.empty();
  if (resuming == !options.scene_path.empty()) {
    std::cerr << "error: give either a scene file or --resume RUN_DIR\n";
    return 2;
  }
  Scene scene;
  try {
    scene =
        load_scene(resuming ? resume_scene_path(options.resume_dir).string() : options.scene_path,
                   options.overrides);
  } catch (const SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  const std::filesystem::path root =
      options.output_root.empty() ? scene.output.directory : options.output_root;
  if (options.plan_only) try {
    auto simulation = make_simulation(scene);
    std::cout << "scene " << scene.name << " (" << scene.source_path << ")\n"
              << "method " << simulation->method_name() << ", end time "
              << scene.time.end_time << "\n";
    for (const PlanItem& item : simulation->plan()) {
      std::cout << "  " << item.what << ": " << item.detail << "\n";
    }
    std::cout << describe_outputs(scene, root / scene.name, make_time_control(scene));
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  try {
    const RunDirectory dir = RunDirectory::prepare(
        scene, resuming ? resume_output_root(options.resume_dir, scene) : options.output_root);
    auto simulation = make_simulation(scene);
    if (!resuming && dir.remove_previous_outputs() > 0 && !options.quiet) {
      std::cerr << "replacing the earlier run in " << dir.path().string() << "/\n";
    }
    dir.write_scene(scene);
    std::optional<ResumePoint> resume;
    if (resuming) resume = resume_run(options.resume_dir, scene, *simulation, std::cerr);

    // SIGINT / SIGTERM: finish the step, write the state, close the files, exit 4.
    clear_stop_request();
    std::signal(SIGINT, [](int) { request_stop(); });
    std::signal(SIGTERM, [](int) { request_stop(); });
    const RunSummary summary =
        run_scene_in(scene, dir, *simulation, resume, !options.quiet);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    if (summary.outcome.interrupted) {
      std::cerr << "interrupted at step " << summary.steps << ", time " << summary.time
                << "; the state there was written\n";
      return 4;
    }
    if (!summary.outcome.failure.empty()) {
      std::cerr << "error: " << scene.name << ": " << summary.outcome.failure << "\n";
      return 3;
    }
    if (!options.quiet) {
      std::cerr << "wrote " << dir.path().string() << "/\n";
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RunOptions>();
  auto* command = app.add_subcommand("run", "Simulate a scene");
  command->add_option("scene", options->scene_path, "Scene file (TOML), e.g. scenes/sod-x.toml")
      ->check(CLI::ExistingFile);
  command
      ->add_option("--resume", options->resume_dir,
                   "Continue the run in RUN_DIR from its newest complete state (instead of a "
                   "scene file)")
      ->check(CLI::ExistingDirectory);
  command->add_option("--set", options->overrides,
                      "Override a scene key: section.key=value (TOML value), repeatable");
  command->add_option("--output", options->output_root,
                      "Folder for run directories (default: the scene's output.directory)");
  command->add_flag("--plan", options->plan_only,
                    "Print the assembled run (modules, grid, memory, outputs) without simulating");
  command->add_flag("--quiet,-q", options->quiet, "No progress line");
  command->callback([options, &exit_code] { exit_code = run(*options); });
}

}  // namespace blast::tools
