// The `blast` command as a user meets it: exit codes, messages, and what it leaves on disk.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "../blast_process.hpp"

namespace fs = std::filesystem;
using blast::test::BlastResult;
using blast::test::fresh_directory;
using blast::test::read;

namespace {

/// Runs `blast ARGS` from the project root and captures what it prints.
BlastResult run_blast(const std::string& arguments) {
  return blast::test::run_blast(arguments, {BLAST_SOURCE_DIR, {}});
}

}  // namespace

TEST_CASE("blast run writes the run directory", "[cli]") {
  const fs::path out = fresh_directory("run");
  const BlastResult r =
      run_blast("run scenes/sod-x.toml --quiet --output " + out.string() + " --set fvm.cfl=0.5");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const fs::path run = out / "sod-x";
  CHECK(fs::exists(run / "scene.toml"));
  CHECK(fs::exists(run / "scene.resolved.toml"));
  CHECK(fs::exists(run / "probes.csv"));
  CHECK_THAT(read(run / "log.txt"), Catch::Contains("status       completed"));
  // The override is part of the scene that ran.
  CHECK_THAT(read(run / "scene.resolved.toml"), Catch::Contains("cfl = 0.5"));
  // probes.csv: a header, the initial row, and the final row at t = 0.2.
  const std::string probes = read(run / "probes.csv");
  CHECK_THAT(probes, Catch::StartsWith("time,step,dt,dt_limit"));
  CHECK_THAT(probes, Catch::Contains("\n0.20000000000000001,"));
}

TEST_CASE("the run log breaks the hybrid's step down by part of the algorithm", "[cli]") {
  const fs::path out = fresh_directory("phases");
  const BlastResult r =
      run_blast("run scenes/sod-hybrid.toml --quiet --set time.end=0.01 --output " + out.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const std::string log = read(out / "sod-hybrid" / "log.txt");
  INFO(log);
  for (const char* part : {"  hybrid step: ", "    1 fvm step: ", "    2-3 flags and regions: ",
                           "    4-5 injection, removal", "    6 SPH sub-steps: ",
                           "    7 deposit SPH -> FVM", "    sph in 4-7: smoothing lengths",
                           "    sph in 4-7: forces"}) {
    CHECK_THAT(log, Catch::Contains(part));
  }
}

TEST_CASE("blast run --plan prints the assembled run and writes nothing", "[cli]") {
  const fs::path out = fresh_directory("plan");
  const BlastResult r = run_blast("run scenes/sedov.toml --plan --output " + out.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("128 x 128 cells") && Catch::Contains("MiB") &&
                           Catch::Contains("probes.csv"));
  CHECK_THAT(r.output, !Catch::Contains("frames/") && !Catch::Contains("states/"));
  CHECK(fs::is_empty(out));
  // Each output the scene asks for is in the plan.
  const BlastResult asked = run_blast(
      "run scenes/sedov.toml --plan --set render.frames=true --set states.enabled=true "
      "--output " + out.string());
  INFO(asked.output);
  REQUIRE(asked.exit_code == 0);
  CHECK_THAT(asked.output, Catch::Contains("frames/density_<step>.png (1024 x 1024") &&
                               Catch::Contains("states/state_<step>.h5 and states.xdmf"));
  CHECK(fs::is_empty(out));
}

TEST_CASE("a scene error names the file, the line and the key, and nothing runs", "[cli]") {
  const fs::path out = fresh_directory("bad-scene");
  const fs::path scene = out / "bad.toml";
  std::ofstream(scene) << "[scene]\nname = \"bad\"\n[domain]\nx = [0.0, 1.0]\ny = [0.0, 1.0]\n"
                          "cell_sise = 0.1\n[ambient]\ndensity = 1.0\npressure = 1.0\n"
                          "[time]\nend = 0.1\n";
  const BlastResult r = run_blast("run " + scene.string() + " --output " + out.string());
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("bad.toml:6") && Catch::Contains("cell_sise"));
  CHECK_FALSE(fs::exists(out / "bad"));
}

TEST_CASE("an impossible value given with --set is refused before the run", "[cli]") {
  const fs::path out = fresh_directory("bad-set");
  const BlastResult r =
      run_blast("run scenes/sod-x.toml --set gas.gamma=1.0 --output " + out.string());
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains("gamma"));
  CHECK_FALSE(fs::exists(out / "sod-x"));
}

TEST_CASE("an unwritable output folder fails before simulating", "[cli]") {
  const fs::path out = fresh_directory("unwritable");
  std::ofstream(out / "a-file") << "not a folder\n";
  const BlastResult r =
      run_blast("run scenes/sod-x.toml --quiet --output " + (out / "a-file").string());
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.output, Catch::Contains("cannot create the run directory"));
}

TEST_CASE("a blow-up stops the run with the cell, step and time, keeping what was written",
          "[cli]") {
  const fs::path out = fresh_directory("blow-up");
  // A fixed step 40 times the CFL limit makes the scheme unstable within a few steps.
  const BlastResult r =
      run_blast("run scenes/sod-x.toml --quiet --set time.fixed_dt=0.05 --output " + out.string());
  INFO(r.output);
  CHECK(r.exit_code == 3);
  CHECK_THAT(r.output, Catch::Contains("non-physical state after step") &&
                           Catch::Contains("cell ("));
  const fs::path run = out / "sod-x";
  CHECK_THAT(read(run / "failure.txt"), Catch::Contains("non-physical state"));
  CHECK_THAT(read(run / "log.txt"), Catch::Contains("status       FAILED"));
  CHECK_THAT(read(run / "probes.csv"), Catch::StartsWith("time,step"));
}

TEST_CASE("scene-help lists every section", "[cli]") {
  const BlastResult r = run_blast("scene-help");
  REQUIRE(r.exit_code == 0);
  for (const char* section : {"[scene]", "[domain]", "[gas]", "[ambient]", "[[region]]", "[fvm]",
                              "[time]", "[output]", "[probes]", "[reference]"}) {
    CHECK_THAT(r.output, Catch::Contains(section));
  }
}
