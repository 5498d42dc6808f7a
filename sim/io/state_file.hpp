// The HDF5 state file, as plain data: its format version, the names in its layout
// (../shared/DESIGN.md, "State file layout"), its metadata, and what a reader gets back. The
// layout, in short (arrays row-major with y slowest, interior cells only):
//
//   /            attributes: format_version, time, step, dt, scene (full TOML text),
//                            code_version; also growth_reference_dt (when set), scene_name,
//                            method, build, threads, gamma
//   /grid        attributes: origin [x0, y0], cell_size [dx, dy], shape [ny, nx], gamma
//                datasets:   density, momentum_x, momentum_y, energy   float64 [ny][nx]
//                            region int8 [ny][nx] (0 FVM only, 1 SPH boundary, 2 SPH active)
//                            velocity_x, velocity_y, pressure  float64 [ny][nx], if asked
//   /particles   attributes: gamma; next_id int64 (the id the next particle laid gets; the
//                            hybrid's, which lays particles as it runs)
//                datasets:   id int64 [N], position [N][2], velocity [N][2], density, pressure,
//                            internal_energy, mass, smoothing_length float64 [N],
//                            region int8 [N] (1 boundary, 2 active, 3 injected this step),
//                            vertex_index int32 [N] = 0..N-1 (the XDMF Polyvertex topology)
//
// Absent parts are absent (an FVM-only run has no /particles). Datasets may be added freely;
// renaming one needs a new format_version.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "run/simulation.hpp"

namespace blast {

/// The version this code writes, and the newest it reads.
inline constexpr std::int64_t k_state_format_version = 1;

/// The float64 [ny][nx] datasets of /grid that a restart needs, in file order.
inline constexpr const char* k_conserved_grid_fields[] = {"density", "momentum_x", "momentum_y",
                                                          "energy"};
/// The float64 [ny][nx] primitive datasets written when the scene asks for them.
inline constexpr const char* k_primitive_grid_fields[] = {"velocity_x", "velocity_y", "pressure"};
/// The float64 [N] datasets of /particles.
inline constexpr const char* k_particle_scalar_fields[] = {"density", "pressure", "internal_energy",
                                                           "mass", "smoothing_length"};

/// The root attributes besides time, step and dt (which live in StateSnapshot).
struct StateMetadata {
  std::int64_t format_version = k_state_format_version;
  std::string scene_text;  ///< the full TOML text of the scene that ran
  std::string scene_name;
  std::string method;        ///< "fvm", ...
  std::string code_version;  ///< version and git revision
  std::string build;         ///< compiler and flags
  std::int64_t threads = 0;  ///< OpenMP threads of the run
};

/// A float64 [ny][nx] dataset of /grid beyond the conserved variables (the primitives, or any
/// dataset added later).
struct NamedGridField {
  std::string name;
  std::vector<double> values;
};

/// Everything read from one state file.
struct LoadedState {
  StateMetadata metadata;
  StateSnapshot snapshot;
  std::vector<NamedGridField> extra_grid_fields;
};

/// One dataset of a state file, as a directory listing shows it.
struct DatasetInfo {
  enum class Type { float64, int64, int32, int8, other };
  std::string path;  ///< "/grid/density"
  Type type = Type::other;
  std::vector<std::uint64_t> shape;
};

/// A state file's metadata and the shapes of its datasets, without their data (for states.xdmf
/// and quick listings).
struct StateHeader {
  StateMetadata metadata;
  double time = 0.0;
  long step = 0;
  double dt = 0.0;
  /// The grid's geometry (data empty), when the file has a grid.
  std::optional<StateSnapshot::Grid> grid;
  std::optional<std::uint64_t> particle_count;
  std::vector<DatasetInfo> datasets;  ///< in /grid and /particles, in file order
};

}  // namespace blast
