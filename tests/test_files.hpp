// Scratch folders and file reading for the tests that write runs to disk (tests/io, tests/tools).
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace blast::test {

namespace fs = std::filesystem;

/// A fresh empty folder under the system's temporary folder, named for the test and the process
/// id, so that tests run side by side (ctest -j, two build trees) never share one.
inline fs::path fresh_directory(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("blast-test-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// The whole text of the file at `path` (empty if it cannot be read).
inline std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace blast::test
