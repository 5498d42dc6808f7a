// Writes one state file (layout in state_file.hpp) from the live views of a run (the grid's
// interior cells only, gathered row by row from the ghosted arrays). The file is written under
// a temporary name and renamed, so a run killed at any moment leaves only complete states.
#pragma once

#include <filesystem>
#include <optional>

#include "io/state_file.hpp"
#include "run/observer.hpp"
#include "run/simulation.hpp"

namespace blast {

/// What one state file records, by reference to the data (which must outlive the call).
struct StateRecord {
  StateMetadata metadata;
  double time = 0.0;
  long step = 0;
  double dt = 0.0;
  std::optional<double> growth_reference_dt;
  double gamma = 1.4;
  std::optional<GridView> grid;
  std::optional<ParticleView> particles;
};

/// The record of a run at one moment: metadata from the scene and the build, data from the
/// simulation's views.
[[nodiscard]] StateRecord state_record(const RunView& view);

struct StateWriteOptions {
  int gzip_level = 0;       ///< 0: uncompressed; 1-9: shuffle + gzip at that level
  bool primitives = false;  ///< also /grid/velocity_x, velocity_y, pressure
  bool checksum = true;     ///< Fletcher-32 per chunk (detects corrupted data on reading)
};

/// Writes `record` to `path` (through `path`.tmp.<pid> and a rename). Throws std::runtime_error
/// naming the file when it cannot; no temporary file is left behind.
void write_state_file(const std::filesystem::path& path, const StateRecord& record,
                      const StateWriteOptions& options = {});

}  // namespace blast
