// The state tools as a user meets them: `blast run --resume`, `blast inspect`, on good and bad
// files, through the real executable.
#include <catch2/catch.hpp>
#include <fstream>

#include "../blast_process.hpp"
#include "io/state_directory.hpp"
#include "io/state_reader.hpp"
#include "io_test_util.hpp"

using namespace blast;
using namespace blast::test;

namespace {

std::vector<std::string> lines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

/// probes.csv rows without the wall_seconds column (the 5th), which differs between runs.
std::vector<std::string> probe_rows(const fs::path& path) {
  std::vector<std::string> rows;
  for (std::string line : lines(path)) {
    std::size_t begin = 0;
    for (int k = 0; k < 4; ++k) begin = line.find(',', begin) + 1;
    line.erase(begin, line.find(',', begin) - begin);
    rows.push_back(line);
  }
  return rows;
}

}  // namespace

TEST_CASE("blast run --resume continues a run to a bit-identical end, probes appended", "[io]") {
  const fs::path dir = fresh_directory("cli-resume");
  {
    std::string text = blast_scene_text();
    text.replace(text.find("[probes]\nenabled = false"), 24, "[probes]\nenabled = true");
    std::ofstream(dir / "io-blast.toml") << text;
  }
  const std::string scene = (dir / "io-blast.toml").string();
  BlastResult r = run_blast("run " + scene + " --quiet --output " + (dir / "whole").string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  // Stopped by max_steps between outputs; its last state is where the resumed run starts.
  r = run_blast("run " + scene + " --quiet --output " + (dir / "parts").string() +
                " --set time.max_steps=9");
  REQUIRE(r.exit_code == 0);
  const fs::path run = dir / "parts" / "io-blast";
  REQUIRE(fs::exists(run / "states" / state_file_name(9)));
  r = run_blast("run --quiet --resume " + run.string() + " --set time.max_steps=1000000000");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("resuming io-blast from " +
                                       (run / "states" / state_file_name(9)).string()));
  CHECK_THAT(r.output, Catch::Contains("not be bit-identical"));  // --set changed the scene

  const auto whole = list_state_files(dir / "whole" / "io-blast" / "states");
  const auto parts = list_state_files(run / "states");
  REQUIRE(whole.back().step == parts.back().step);
  require_identical(read_state_file(whole.back().path).snapshot,
                    read_state_file(parts.back().path).snapshot);
  CHECK(probe_rows(dir / "whole" / "io-blast" / "probes.csv") == probe_rows(run / "probes.csv"));
  CHECK(fs::exists(run / "log.before-9.txt"));

  r = run_blast("run --quiet --resume " + (dir / "nowhere").string());
  CHECK(r.exit_code != 0);
  r = run_blast("run --quiet " + scene + " --resume " + run.string());
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("either a scene file or --resume"));
}

TEST_CASE("a fresh blast run replaces the earlier run's states and probes in its folder",
          "[io]") {
  const fs::path dir = fresh_directory("cli-rerun");
  {
    std::string text = blast_scene_text();
    text.replace(text.find("[probes]\nenabled = false"), 24, "[probes]\nenabled = true");
    std::ofstream(dir / "io-blast.toml") << text;
  }
  const std::string scene = (dir / "io-blast.toml").string();
  const std::string output = " --quiet --output " + (dir / "runs").string();
  BlastResult r = run_blast("run " + scene + output);
  REQUIRE(r.exit_code == 0);
  const fs::path run = dir / "runs" / "io-blast";
  const auto first = list_state_files(run / "states");
  REQUIRE(first.back().step > 9);
  // The second, shorter run: nothing of the first may remain.
  r = run_blast("run " + scene + " --output " + (dir / "runs").string() +
                " --set time.max_steps=9");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("replacing the earlier run in " + run.string()));
  const auto second = list_state_files(run / "states");
  REQUIRE(!second.empty());
  CHECK(second.back().step == 9);
  const auto rows = lines(run / "probes.csv");
  CHECK(rows.back().find(",9,") != std::string::npos);
  // A scene that fails to build leaves the earlier run alone.
  r = run_blast("run " + scene + output + " --set domain.cell_size=10.0");
  CHECK(r.exit_code != 0);
  CHECK(list_state_files(run / "states").size() == second.size());
}

TEST_CASE("blast inspect summarises a state and names what is wrong with a bad file", "[io]") {
  const fs::path dir = fresh_directory("cli-inspect");
  std::ofstream(dir / "io-blast.toml") << blast_scene_text("primitives = true\n");
  BlastResult r = run_blast("run " + (dir / "io-blast.toml").string() + " --quiet --output " +
                            dir.string() + " --set time.max_steps=3");
  REQUIRE(r.exit_code == 0);
  const fs::path state = dir / "io-blast" / "states" / state_file_name(3);
  r = run_blast("inspect " + state.string());
  INFO(r.output);
  CHECK(r.exit_code == 0);
  for (const char* expected : {"scene        io-blast (method fvm", "step         3",
                               "grid         40 x 40 cells of 0.025 x 0.025", "density",
                               "momentum_x", "pressure", "fvm only 1600", "particles    none"}) {
    CHECK_THAT(r.output, Catch::Contains(expected));
  }
  std::ofstream(dir / "text.h5") << "hello\n";
  std::ofstream(dir / "cut.h5", std::ios::binary) << std::ifstream(state, std::ios::binary).rdbuf();
  fs::resize_file(dir / "cut.h5", fs::file_size(state) / 2);
  r = run_blast("inspect " + (dir / "text.h5").string() + " " + (dir / "cut.h5").string());
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.output,
             Catch::Contains("error: " + (dir / "text.h5").string() + ": not an HDF5 file"));
  CHECK_THAT(r.output, Catch::Contains("error: " + (dir / "cut.h5").string() + ": "));
  CHECK_THAT(r.output, !Catch::Contains("HDF5-DIAG"));  // HDF5's own error stack stays quiet
}
