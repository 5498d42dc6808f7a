// `blast compare COMPARE.toml`: run the paper's blast with every method the compare file names
// (FVM, SPH, hybrid, and the 1D radial reference), one after the other, and write one report
// folder <output>/compare-<name>/ (see compare/compare_report.hpp for its files).
#include <csignal>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "commands.hpp"
#include "compare/compare.hpp"
#include "compare/compare_data.hpp"
#include "compare/compare_params.hpp"
#include "compare/compare_report.hpp"
#include "compare/compare_runner.hpp"
#include "io/run_directory.hpp"
#include "run/run_loop.hpp"
#include "scene/scene_error.hpp"

namespace blast::tools {
namespace fs = std::filesystem;
namespace {

struct CompareOptions {
  std::string compare_path;
  std::vector<std::string> overrides;
  std::string output_root;
  bool reuse = false;
  bool quiet = false;
  bool keys = false;
};

/// A compare file given by its name alone ("blast-1kt") is scenes/compare/<name>.toml.
std::string resolve_path(const std::string& given) {
  if (fs::is_regular_file(given) || given.find('/') != std::string::npos ||
      given.ends_with(".toml")) {
    return given;
  }
  return "scenes/compare/" + given + ".toml";
}

/// --set compare.key=v: the compare file; METHOD:section.key=v: that method's scene only;
/// section.key=v: every method's scene.
void split_overrides(const std::vector<std::string>& all, std::vector<std::string>& compare,
                     std::vector<std::string>& scenes,
                     std::map<Method, std::vector<std::string>>& methods) {
  for (const std::string& o : all) {
    if (o.starts_with("compare.")) {
      compare.push_back(o);
      continue;
    }
    bool own = false;
    for (Method m : {Method::fvm, Method::sph, Method::hybrid}) {
      const std::string prefix = std::string(method_name(m)) + ":";
      if (o.starts_with(prefix)) {
        methods[m].push_back(o.substr(prefix.size()));
        own = true;
      }
    }
    if (!own) scenes.push_back(o);
  }
}

int compare(const CompareOptions& options) {
  if (options.keys) {
    std::cout << compare_reference_markdown();
    return 0;
  }
  if (options.compare_path.empty()) {
    std::cerr << "error: give a compare file (or --keys)\n";
    return 2;
  }
  std::vector<std::string> compare_set, scene_set;
  std::map<Method, std::vector<std::string>> method_set;
  split_overrides(options.overrides, compare_set, scene_set, method_set);
  Compare c;
  try {
    c = load_compare(resolve_path(options.compare_path), compare_set, scene_set, method_set);
  } catch (const SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  if (!options.output_root.empty()) c.output_directory = options.output_root;
  const fs::path folder = fs::path(c.output_directory) / compare_folder_name(c);
  // The report folder must be writable before anything is simulated.
  try {
    std::error_code error;
    fs::create_directories(folder, error);
    if (error) {
      throw std::runtime_error("cannot create the report folder " + folder.string() + ": " +
                               error.message());
    }
    write_file_atomically(folder / "compare.toml", c.source_text);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  std::cerr << "compare " << c.name << ": " << c.methods.size() << " method"
            << (c.methods.size() == 1 ? "" : "s") << (c.reference ? " + reference" : "")
            << " to t = " << c.end_time << " s -> " << folder.string() << "/\n";
  clear_stop_request();
  std::signal(SIGINT, [](int) { request_stop(); });
  std::signal(SIGTERM, [](int) { request_stop(); });
  CompareRuns runs = run_compare(c, folder, options.reuse, !options.quiet, std::cerr);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  try {
    const CompareData data = load_compare_data(c, runs);
    write_compare_report(folder, c, runs, data);
  } catch (const std::exception& e) {
    std::cerr << "error: writing the report: " << e.what() << "\n";
    return 1;
  }
  std::size_t failed = 0;
  for (const MethodRun& r : runs.methods) failed += r.ok() ? 0 : 1;
  std::cerr << "wrote " << (folder / "report.md").string();
  if (failed) std::cerr << "; " << failed << " method(s) did not complete (see report.md)";
  std::cerr << "\n";
  return runs.interrupted ? 4 : failed ? 3 : 0;
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<CompareOptions>();
  auto* command = app.add_subcommand(
      "compare", "Run a blast with several methods and the radial reference; write one report");
  command->add_option("compare", options->compare_path,
                      "Compare file (TOML), e.g. scenes/compare/blast-1kt.toml, or its name "
                      "(blast-1kt)");
  command->add_option("--set", options->overrides,
                      "compare.key=value (the compare file), section.key=value (every method's "
                      "scene) or METHOD:section.key=value (one method's), repeatable");
  command->add_option("--output", options->output_root,
                      "Folder for the report folder (default: the compare file's output)");
  command->add_flag("--reuse", options->reuse,
                    "Keep a method's run (and the reference) when its folder holds a complete "
                    "run of the same scene; rebuild the report from it");
  command->add_flag("--quiet,-q", options->quiet, "No progress lines");
  command->add_flag("--keys", options->keys, "Print every compare-file key (Markdown table)");
  command->callback([options, &exit_code] { exit_code = compare(*options); });
}

}  // namespace blast::tools
