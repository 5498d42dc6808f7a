// `blast replay` re-renders a run's frames and lineouts from its states alone: with the run's own
// settings byte for byte the same PNG and CSV files, and with other fields, colour maps, ranges,
// windows, steps and lineouts as asked.
#include <catch2/catch.hpp>
#include <map>

#include "../blast_process.hpp"
#include "io_test_util.hpp"

using namespace blast;
using namespace blast::test;

namespace {

/// Every file below `dir` (relative name -> bytes).
std::map<std::string, std::string> files_below(const fs::path& dir) {
  std::map<std::string, std::string> files;
  if (!fs::exists(dir)) return files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::ifstream in(e.path(), std::ios::binary);
    files[fs::relative(e.path(), dir).string()] =
        std::string(std::istreambuf_iterator<char>(in), {});
  }
  return files;
}

}  // namespace

TEST_CASE("blast replay reproduces a run's frames and lineouts byte for byte", "[io][render]") {
  const fs::path dir = fresh_directory("replay");
  std::ofstream(dir / "io-blast.toml") << blast_scene_text() << R"(
[render]
frames = true
width = 320
height = 320

[[lineout]]
start = [0.0, 0.55]
end = [1.0, 0.55]
)";
  BlastResult r =
      run_blast("run " + (dir / "io-blast.toml").string() + " --quiet --output " + dir.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const fs::path run = dir / "io-blast";
  const auto frames = files_below(run / "frames"), lineouts = files_below(run / "lineouts");
  REQUIRE(frames.size() == 6);  // the initial state, four outputs and the end
  REQUIRE(!lineouts.empty());
  fs::remove_all(run / "frames");
  fs::remove_all(run / "lineouts");

  r = run_blast("replay " + run.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("replayed 6 states"));
  CHECK(files_below(run / "frames") == frames);
  CHECK(files_below(run / "lineouts") == lineouts);

  // Another field, colour map, range, window, a subset of steps and a new lineout, elsewhere.
  const fs::path other = dir / "other";
  r = run_blast("replay " + run.string() +
                " --field pressure --colormap inferno_r --range 0:0.5 --window 0.2:0.8,0.25:0.85"
                " --steps 1: --lineout 0.4,0:0.4,1 --output " +
                other.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const auto replayed = files_below(other / "frames");
  CHECK(replayed.size() == 5);  // all but the initial state
  for (const auto& [name, bytes] : replayed) CHECK(name.starts_with("pressure_"));
  CHECK(!files_below(other / "lineouts").empty());

  r = run_blast("replay " + run.string() + " --field presure");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("presure"));
  r = run_blast("replay " + run.string() + " --range 1");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("--range 1: expected two values"));
  r = run_blast("replay " + run.string() + " --steps 900:");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.output, Catch::Contains("no states in"));
}

TEST_CASE("replayed schlieren frames match the run's where waves leave the domain",
          "[io][render]") {
  // |grad rho| at the edge cells reads the ghost cells: the run must show its observers ghosts
  // filled from the current interior, as a replay fills them. Liska-Wendroff 3 sends its shocks
  // through the outflow boundaries.
  const fs::path dir = fresh_directory("replay-walls");
  BlastResult r = run_blast("run '" BLAST_SOURCE_DIR "/scenes/riemann2d-3.toml' --quiet --output " +
                            dir.string() +
                            " --set domain.cell_size=0.02 --set states.enabled=true"
                            " --set render.frames=true --set render.field=schlieren"
                            " --set render.width=200 --set render.height=200");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const fs::path run = dir / "riemann2d-3";
  const auto frames = files_below(run / "frames");
  REQUIRE(frames.size() >= 2);
  fs::remove_all(run / "frames");
  r = run_blast("replay " + run.string());
  REQUIRE(r.exit_code == 0);
  CHECK(files_below(run / "frames") == frames);
}
