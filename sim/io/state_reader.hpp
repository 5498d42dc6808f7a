// Reads state files (layout in state_file.hpp) and says clearly what is wrong with one that is
// not a complete state of a known format: missing or unreadable, not HDF5, truncated, HDF5
// without the layout, a newer format_version, corrupted data (the per-chunk checksums), wrong
// shapes. Never crashes on such files; HDF5's own error printing is silenced.
#pragma once

#include <filesystem>
#include <stdexcept>

#include "io/state_file.hpp"

namespace blast {

/// What is wrong with a state file: "<path>: <problem>".
class StateFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The metadata and dataset shapes, without reading the arrays. Throws StateFileError.
[[nodiscard]] StateHeader read_state_header(const std::filesystem::path& path);

struct StateReadOptions {
  bool particles = true;          ///< read /particles when present
  bool extra_grid_fields = true;  ///< read the primitives and other added [ny][nx] datasets
};

/// The whole state, every dataset checked for presence, type and shape. Throws StateFileError.
[[nodiscard]] LoadedState read_state_file(const std::filesystem::path& path,
                                          const StateReadOptions& options = {});

}  // namespace blast
