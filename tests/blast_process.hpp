// Runs the `blast` executable as a user would, through the shell, and captures what it prints
// and its exit code. The test target must define BLAST_EXECUTABLE (its path, see
// tests/tools/CMakeLists.txt and tests/io/CMakeLists.txt).
#pragma once

#include <sys/wait.h>

#include <array>
#include <catch2/catch.hpp>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "test_files.hpp"

namespace blast::test {

struct BlastResult {
  int exit_code = -1;  ///< -1 when blast did not exit normally (a signal)
  std::string output;  ///< stdout and stderr together
};

struct BlastOptions {
  /// The folder blast runs in; none: the test's own working directory.
  std::optional<fs::path> working_directory;
  /// Variables set for blast alone, e.g. {"OMP_NUM_THREADS", "1"}; the rest is inherited.
  std::vector<std::pair<std::string, std::string>> environment;
};

/// Runs `blast ARGUMENTS` (a shell word list, quoted by the caller where needed).
inline BlastResult run_blast(const std::string& arguments, const BlastOptions& options = {}) {
  std::string command;
  if (options.working_directory) command += "cd '" + options.working_directory->string() + "' && ";
  for (const auto& [name, value] : options.environment) command += name + "='" + value + "' ";
  command += "'" BLAST_EXECUTABLE "' " + arguments + " 2>&1";
  BlastResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe);
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) result.output += buffer.data();
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace blast::test
