// `blast study STUDY.toml`: run every point of an accuracy-versus-cost study in this process and
// write <output>/<name>/study.csv, study.md and study.png.
#include <csignal>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "run/run_loop.hpp"
#include "scene/scene_error.hpp"
#include "study/study.hpp"
#include "study/study_params.hpp"
#include "study/study_report.hpp"
#include "study/study_runner.hpp"

namespace blast::tools {
namespace {

struct StudyOptions {
  std::string study_path;
  std::string output_root;
  bool list_only = false;
  bool keys = false;
};

int study(const StudyOptions& options) {
  if (options.keys) {
    std::cout << study_reference_markdown();
    return 0;
  }
  if (options.study_path.empty()) {
    std::cerr << "error: give a study file (or --keys)\n";
    return 2;
  }
  Study study;
  try {
    study = load_study(options.study_path);
  } catch (const SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  if (!options.output_root.empty()) study.output_directory = options.output_root;
  const std::filesystem::path directory =
      std::filesystem::path(study.output_directory) / study.name;
  if (options.list_only) {
    for (const StudyPoint& p : study_points(study)) std::cout << p.label << "\n";
    return 0;
  }
  std::cerr << "study " << study.name << ": " << study_points(study).size() << " points of "
            << study.scene_path << " -> " << directory.string() << "/\n";
  // SIGINT / SIGTERM: the point in progress stops after its step, the points so far are written.
  std::signal(SIGINT, [](int) { request_stop(); });
  std::signal(SIGTERM, [](int) { request_stop(); });
  StudyResults results = run_study(study, std::cerr);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  try {
    write_study(directory, study, results);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  std::size_t failed = 0;
  for (const auto& r : results.points) failed += r.ok() ? 0 : 1;
  std::cerr << "wrote " << directory.string() << "/ (study.csv, study.md, study.png)";
  if (failed) std::cerr << "; " << failed << " of " << results.points.size()
                        << " points did not complete (see study.md)";
  std::cerr << "\n";
  return results.interrupted ? 4 : 0;
}

}  // namespace

void add_study_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<StudyOptions>();
  auto* command =
      app.add_subcommand("study", "Accuracy against cost: run a study file's points, write a "
                                  "table and a plot");
  command->add_option("study", options->study_path, "Study file (TOML), e.g. "
                                                    "scenes/studies/sod-cost.toml")
      ->check(CLI::ExistingFile);
  command->add_option("--output", options->output_root,
                      "Folder for the study folder (default: the study's output)");
  command->add_flag("--list", options->list_only, "Print the points and exit");
  command->add_flag("--keys", options->keys, "Print every study-file key (Markdown tables)");
  command->callback([options, &exit_code] { exit_code = study(*options); });
}

}  // namespace blast::tools
