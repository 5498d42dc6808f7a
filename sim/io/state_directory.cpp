// See state_directory.hpp.
#include "io/state_directory.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "io/state_reader.hpp"

namespace blast {

std::string state_file_name(long step) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "state_%06ld.h5", step);
  return buffer;
}

std::optional<long> state_file_step(const std::string& name) {
  constexpr std::string_view prefix = "state_", suffix = ".h5";
  if (name.size() <= prefix.size() + suffix.size() || !name.starts_with(prefix) ||
      !name.ends_with(suffix)) {
    return std::nullopt;
  }
  const std::string digits =
      name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.size() > 18 ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return std::nullopt;
  }
  return std::stol(digits);
}

std::vector<StateFileEntry> list_state_files(const std::filesystem::path& states_dir) {
  std::vector<StateFileEntry> files;
  std::error_code error;
  if (!std::filesystem::is_directory(states_dir, error)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(states_dir, error)) {
    if (auto step = state_file_step(entry.path().filename().string())) {
      files.push_back({*step, entry.path()});
    }
  }
  std::sort(files.begin(), files.end(),
            [](const StateFileEntry& a, const StateFileEntry& b) { return a.step < b.step; });
  return files;
}

NewestState find_newest_state(const std::filesystem::path& states_dir) {
  const std::vector<StateFileEntry> files = list_state_files(states_dir);
  NewestState newest;
  for (auto it = files.rbegin(); it != files.rend(); ++it) {
    try {
      newest.state = read_state_file(it->path);
      if (newest.state.snapshot.step != it->step) {
        throw StateFileError(it->path.string() + ": its step attribute is " +
                             std::to_string(newest.state.snapshot.step) +
                             ", not the step in its name");
      }
      newest.path = it->path;
      return newest;
    } catch (const StateFileError& e) {
      newest.skipped.push_back(e.what());
    }
  }
  std::string why = "no complete state in " + states_dir.string();
  if (files.empty()) why += " (no state_<step>.h5 files; did the scene enable [states]?)";
  for (const std::string& s : newest.skipped) why += "\n  " + s;
  throw std::runtime_error(why);
}

}  // namespace blast
