// Runs the methods of a comparison one after the other, each into its own run directory
// <report>/runs/<scene-name>/ (the layout of `blast run`), and the radial reference into
// <report>/reference/; with `reuse`, a run whose directory holds a complete run of the same
// scene (and a reference of the same inputs) is kept instead of simulated again.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "compare/compare.hpp"
#include "compare/compare_reference.hpp"

namespace blast::tools {

struct MethodRun {
  Method method = Method::fvm;
  const Scene* scene = nullptr;
  std::filesystem::path dir;  ///< its run directory
  bool reused = false;
  std::string reuse_note;     ///< why an existing run was not reused (empty if none existed)
  std::string status = "ok";  ///< "ok", or what went wrong
  [[nodiscard]] bool ok() const { return status == "ok"; }
};

struct CompareRuns {
  std::vector<MethodRun> methods;
  bool has_reference = false;
  ReferenceResult reference;
  bool reference_reused = false;
  bool interrupted = false;
};

/// Why the run in `dir` is not a complete run of `scene` through `times` (empty: it is): the
/// scene copy differs, the log does not say completed, probes.csv stops early, a state is
/// missing at a report time.
[[nodiscard]] std::string reuse_problem(const Scene& scene, const std::filesystem::path& dir,
                                        const std::vector<double>& times);

/// The run directory of a method inside the report folder.
[[nodiscard]] std::filesystem::path method_run_dir(const std::filesystem::path& report,
                                                   const Scene& scene);

/// Runs (or reuses) every method and the reference, printing a line per method and the run
/// loop's progress / ETA lines on `progress`. A method that fails is recorded and the next runs.
[[nodiscard]] CompareRuns run_compare(const Compare& compare, const std::filesystem::path& report,
                                      bool reuse, bool show_progress, std::ostream& progress);

/// Writes reference/inputs.txt, summary.csv and profile_<k>.csv; reads them back.
void write_reference(const std::filesystem::path& folder, const Compare& compare,
                     const ReferenceResult& reference);
/// Throws std::runtime_error when the folder does not hold a reference of these inputs.
[[nodiscard]] ReferenceResult read_reference(const std::filesystem::path& folder,
                                             const Compare& compare);

}  // namespace blast::tools
