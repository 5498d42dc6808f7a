// The states/ folder of a run directory: file names state_<step>.h5 (at least 6 digits), the
// listing in step order, and the newest state that reads back completely (what a restart
// continues from; a damaged newer file is skipped and reported, not trusted).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/state_file.hpp"

namespace blast {

/// "state_000123.h5".
[[nodiscard]] std::string state_file_name(long step);

/// The step of a file named state_<digits>.h5 (nothing else: temporary files have a suffix).
[[nodiscard]] std::optional<long> state_file_step(const std::string& file_name);

struct StateFileEntry {
  long step = 0;
  std::filesystem::path path;
};

/// The state files of `states_dir`, by step; empty if the folder does not exist.
[[nodiscard]] std::vector<StateFileEntry> list_state_files(const std::filesystem::path& states_dir);

struct NewestState {
  std::filesystem::path path;
  LoadedState state;
  std::vector<std::string> skipped;  ///< newer files that did not read back, with the reason
};

/// The newest state of `states_dir` that reads back completely. Throws std::runtime_error
/// (listing what was wrong with each file) when there is none.
[[nodiscard]] NewestState find_newest_state(const std::filesystem::path& states_dir);

}  // namespace blast
