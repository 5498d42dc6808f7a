// An accuracy-versus-cost study (`blast study STUDY.toml`): one base scene with an exact or
// reference answer, and the axes to sweep (method, resolution, and any scene key). The study
// file is validated like a scene (file:line: [section] key ...); every point is checked by
// parsing the scene with its overrides before anything runs.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace blast {

/// What the point's result is compared with.
enum class StudyReference {
  scene,   ///< the base scene's [reference]: exact Riemann (shock tubes) or Sedov-Taylor (blasts)
  radial,  ///< the 1D cylindrical solver (reference/radial_solver) on a much finer radial grid
};

/// The error that the plot, the Pareto front and the headline convergence order use.
enum class StudyError {
  density_l1,    ///< mean |rho - rho_exact| over the tube (shock tubes)
  shock_radius,  ///< |R - R_ref| / R_ref of the radius of peak (azimuthal mean) density
  profile_l1,    ///< mean |rho - rho_ref(r)| / rho_ambient over the disc r < 1.2 R_ref
};

/// A further axis: a scene key ("hybrid.beta") and the values it takes, as TOML literals.
struct StudyAxis {
  std::string key;
  std::vector<std::string> values;  ///< TOML literals ("4", "\"exact\"")
  std::vector<Method> methods;      ///< applies to these methods only; empty: to all
  std::string location;             ///< "file:line" of the axis, for messages
};

struct Study {
  std::string name;
  std::string description;
  std::string source_path;  ///< the study file
  std::string scene_path;   ///< the base scene, resolved against the study file's folder
  std::vector<Method> methods;
  std::vector<double> resolutions;  ///< [domain] cell_size of the points (see study_points)
  /// Per-method resolutions ([study] sph_resolutions, ...) that replace `resolutions` for that
  /// method: SPH costs far more per element than the FVM, so it gets coarser points.
  std::map<Method, std::vector<double>> method_resolutions;
  std::vector<std::string> overrides;  ///< --set overrides of every point, before the axes'
  std::vector<StudyAxis> axes;
  StudyReference reference = StudyReference::scene;
  StudyError error = StudyError::density_l1;
  int radial_cells = 20000;             ///< cells of the radial reference on [0, outer radius]
  /// OpenMP threads of every point. One by default: on a shared or loaded machine the barrier
  /// waits of small parallel loops dominate a 2-thread run's wall time (measured: 0.03 s on one
  /// thread against 0.3-2 s on two for the same 1,600-cell Sod run), so the study would time
  /// the scheduler, not the method.
  int threads = 1;
  /// Each point runs this many times; the fastest run's costs are kept (the results are the
  /// same every time), which takes out some of the noise of a shared machine.
  int repeats = 1;
  std::optional<double> point_wall_limit;  ///< s: a point still running after this is stopped
  /// The cost the plot and the Pareto front use: wall time (what a user waits), or CPU time
  /// (steadier on a loaded, shared machine, where a point may get a fraction of a core).
  bool plot_cpu_time = false;
  std::string output_directory = "runs/studies";
  /// Shock tubes: the strip across the tube is this many cells (or particles) wide at every
  /// resolution, so that the cost grows as in 1D; unset: the base scene's extent.
  std::optional<int> tube_rows;
  std::string tube_axis;        ///< "y" for a tube along x, "x" for one along y
  double tube_low = 0.0;        ///< the strip's lower edge (from the base scene)
  /// "file:line" of the keys whose values become overrides, so that a point whose scene does
  /// not parse is reported at the study line that made it.
  std::string set_location, resolutions_location;
};

/// One run of the study: a method, a resolution and one value of every further axis.
struct StudyPoint {
  Method method = Method::fvm;
  double resolution = 0.0;
  std::vector<std::pair<std::string, std::string>> settings;  ///< axis key -> value (TOML)
  std::vector<std::string> overrides;  ///< everything the point sets, as --set overrides
  std::string label;                   ///< "sph dx=0.005 hybrid.beta=4"
};

/// Reads and validates the study file. Throws SceneError (each problem "file:line: [section]
/// ...") for a bad study file, and for a point whose scene does not parse.
Study load_study(const std::string& path);

/// The resolutions of `method`: its own list if the study gives one, else `resolutions`.
[[nodiscard]] const std::vector<double>& resolutions_of(const Study& study, Method method);

/// The points: methods x resolutions x the values of every axis that applies to the method.
/// The resolution sets [domain] cell_size; for SPH also [sph] particle_spacing (the particles
/// are the resolution), for the hybrid it is the FVM cells (particles at cell_size / beta).
[[nodiscard]] std::vector<StudyPoint> study_points(const Study& study);

/// The scene of a point (base scene + study overrides + the point's), named after the study.
[[nodiscard]] Scene point_scene(const Study& study, const StudyPoint& point);

std::string_view study_error_name(StudyError error);

}  // namespace blast
