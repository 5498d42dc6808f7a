// A method comparison (`blast compare COMPARE.toml`): the paper's blast run with several methods
// (FVM, SPH, hybrid: one scene each) and the 1D radial reference, reported together at the
// paper's lineout times (Myers et al. 2024, Figs. 6-9 and 11-14). The compare file is validated
// like a scene (file:line: [compare] ...); every method's scene is parsed with the compare's
// overrides before anything runs.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace blast {

struct Compare {
  std::string name;
  std::string description;
  std::string source_path;  ///< the compare file
  std::string source_text;  ///< its text after the compare.* overrides (copied into the report)
  std::vector<Method> methods;  ///< the simulated methods, in the order they run
  bool reference = false;       ///< "reference" is among the methods: the 1D radial solver
  std::map<Method, std::string> scene_paths;  ///< resolved against the compare file's folder
  std::vector<double> times;  ///< report times, ascending, each <= end_time
  double end_time = 0.0;      ///< every run ends here; the last report time
  int reference_cells = 20000;
  /// Outer radius of the reference grid; unset: the farthest domain corner of any method scene.
  std::optional<double> reference_radius;
  int curve_samples = 200;        ///< reference samples (and speed-up samples) over [0, end]
  int probe_every_steps = 10;     ///< [probes] every_steps of every run
  double lineout_band = 0.6;      ///< particles within this many spacings of the lineout
  std::optional<double> lineout_length;  ///< m; unset: 1.3 x the largest shock radius
  std::string output_directory = "runs";  ///< the report goes to <output>/compare-<name>/
  /// The scene of each simulated method with every override applied (as it will run).
  std::map<Method, Scene> scenes;
  /// The overrides each scene was parsed with, for the report.
  std::map<Method, std::vector<std::string>> scene_overrides;
};

/// Reads and validates the compare file. `compare_overrides` are --set compare.key=value;
/// `scene_overrides` are --set section.key=value, applied to every method scene, and
/// `method_overrides` those given as --set METHOD:section.key=value. Throws SceneError, each
/// problem "file:line: [compare] ..." (or "--set ...: ...").
Compare load_compare(const std::string& path, const std::vector<std::string>& compare_overrides,
                     const std::vector<std::string>& scene_overrides,
                     const std::map<Method, std::vector<std::string>>& method_overrides);

/// The report folder: <output>/compare-<name>.
[[nodiscard]] std::string compare_folder_name(const Compare& compare);

/// "fvm", "sph", "hybrid", and "reference" for the radial solver.
inline constexpr const char* k_reference_name = "reference";

}  // namespace blast
