// Every file of the fuzz corpus (tests/fuzz/corpus/scene, .../state) through the fuzz targets'
// own entry points, so that what the fuzzers found keeps being checked by every build, with or
// without clang. An input that crashed a reader before its fix is in the corpus under a name
// saying what it found (README.md).
#include <catch2/catch.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "fuzz_entries.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> corpus(const char* name) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(fs::path(BLAST_FUZZ_CORPUS) / name)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::uint8_t> bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

// Read by LeakSanitizer in the sanitizer build (tools/setup.sh sanitize), ignored otherwise.
extern "C" const char* __lsan_default_suppressions() { return blast::fuzz::k_lsan_suppressions; }

TEST_CASE("the scene fuzz corpus replays without a crash or a foreign exception",
          "[fuzz][scene]") {
  const auto files = corpus("scene");
  REQUIRE(files.size() >= 10);
  int accepted = 0;
  for (const fs::path& file : files) {
    INFO(file.filename().string());
    const auto bytes = bytes_of(file);
    bool ok = false;
    REQUIRE_NOTHROW(ok = blast::fuzz::scene_input(bytes));
    accepted += ok;
  }
  // The seeds include valid scenes: the corpus exercises the validator, not only TOML errors.
  CHECK(accepted >= 3);
}

TEST_CASE("the state fuzz corpus replays without a crash or a foreign exception",
          "[fuzz][io]") {
  const auto files = corpus("state");
  REQUIRE(files.size() >= 5);
  int accepted = 0;
  for (const fs::path& file : files) {
    INFO(file.filename().string());
    const auto bytes = bytes_of(file);
    bool ok = false;
    REQUIRE_NOTHROW(ok = blast::fuzz::state_input(bytes));
    accepted += ok;
  }
  CHECK(accepted >= 2);  // the writer's own files are among the seeds
}
