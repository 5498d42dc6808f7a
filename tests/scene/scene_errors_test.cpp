// Every validation error of the scene parser: each message names the file, the line and the key.
#include <catch2/catch.hpp>

#include "scene_test_util.hpp"

using namespace blast;
using namespace blast::test;
using Catch::Contains;
using Catch::StartsWith;

namespace {
/// A circle charge region appended to the minimal scene.
std::string with_region(const std::string& region_body) {
  return k_minimal_scene + "\n[[region]]\n" + region_body;
}
}  // namespace

TEST_CASE("unknown key is reported with its line and a suggestion", "[scene][errors]") {
  const std::string text = replaced(k_minimal_scene, "cell_size = 0.1", "cell_sise = 0.1");
  const std::string message = error_of(text);
  CHECK(line_of(text, "cell_sise") == 7);
  CHECK_THAT(message, StartsWith("a.toml:7: [domain] unknown key 'cell_sise' "
                                 "(did you mean 'cell_size'?)"));
  // The required cell_size is then missing too, located at the [domain] header (line 4).
  CHECK_THAT(message, Contains("a.toml:4: [domain] missing required key 'cell_size'"));
}

TEST_CASE("unknown section is an error", "[scene][errors]") {
  const std::string text = k_minimal_scene + "\n[gass]\ngamma = 1.3\n";
  CHECK_THAT(error_of(text),
             StartsWith(at(text, "[gass]") + "unknown section [gass] (did you mean [gas]?)"));
  const std::string stray = "gamma = 1.3\n" + k_minimal_scene;
  CHECK_THAT(error_of(stray),
             StartsWith("a.toml:1: key 'gamma' is outside of any section (it belongs in [gas]?)"));
  const std::string array = k_minimal_scene + "\n[[gas]]\ngamma = 1.3\n";
  CHECK_THAT(error_of(array), StartsWith(at(array, "[[gas]]") + "[gas] must be a single table"));
  const std::string single = k_minimal_scene + "\n[region]\nshape = \"box\"\n";
  CHECK_THAT(error_of(single), StartsWith(at(single, "[region]") + "[[region]] must be written"));
}

TEST_CASE("wrong types are reported with what was found", "[scene][errors]") {
  std::string text = replaced(k_minimal_scene, "cell_size = 0.1", "cell_size = \"0.1\"");
  CHECK_THAT(error_of(text), StartsWith(at(text, "cell_size") +
                                        "[domain] cell_size must be a real number, got string"));
  text = replaced(k_minimal_scene, "y = [0.0, 0.5]", "y = [0.0, 0.5, 1.0]");
  CHECK_THAT(error_of(text), StartsWith(at(text, "y = ") + "[domain] y must be an array of 2 "
                                                           "real numbers, got 3 of them"));
  text = replaced(k_minimal_scene, "y = [0.0, 0.5]", "y = [0.0, \"a\"]");
  CHECK_THAT(error_of(text), Contains(at(text, "y = ") + "[domain] y must be"));
  text = k_minimal_scene + "[probes]\nevery_steps = 2.5\n";
  CHECK_THAT(error_of(text), StartsWith(at(text, "every_steps") +
                                        "[probes] every_steps must be an integer, got real"));
  text = k_minimal_scene + "[output]\nprogress = 1\n";
  CHECK_THAT(error_of(text), StartsWith(at(text, "progress") + "[output] progress must be a "
                                                               "boolean"));
  text = k_minimal_scene + "[fvm]\nlimiter = \"mc5\"\n";
  CHECK_THAT(error_of(text),
             StartsWith(at(text, "limiter") + "[fvm] limiter = \"mc5\" must be one of: mc, mc4 "
                                              "(did you mean \"mc4\"?)"));
}

TEST_CASE("missing required keys name the section header, or just the file", "[scene][errors]") {
  std::string text = replaced(k_minimal_scene, "pressure = 1.0\n", "");
  CHECK_THAT(error_of(text),
             StartsWith(at(text, "[ambient]") + "[ambient] missing required key 'pressure'"));
  text = replaced(k_minimal_scene, "[time]\nend = 0.1\n", "");
  CHECK_THAT(error_of(text), StartsWith("a.toml: [time] missing required key 'end'"));
  text = replaced(k_minimal_scene, "name = \"minimal\"\n", "");
  CHECK_THAT(error_of(text), StartsWith("a.toml:1: [scene] missing required key 'name'"));
}

TEST_CASE("densities and pressures must be positive", "[scene][errors]") {
  std::string text = replaced(k_minimal_scene, "density = 1.0", "density = 0");
  CHECK_THAT(error_of(text),
             StartsWith(at(text, "density = 0") + "[ambient] density = 0 must be > 0"));
  text = replaced(k_minimal_scene, "pressure = 1.0", "pressure = -1.5");
  CHECK_THAT(error_of(text),
             StartsWith(at(text, "pressure = -1.5") + "[ambient] pressure = -1.5 must be > 0"));
  text = with_region("shape = \"box\"\nbox = [0, 0.5, 0, 0.5]\ndensity = -1\npressure = 1\n");
  CHECK_THAT(error_of(text),
             StartsWith(at(text, "density = -1") + "[region.0] density = -1 must be > 0"));
  text = with_region("shape = \"box\"\nbox = [0, 0.5, 0, 0.5]\ndensity = 1\npressure = 0.0\n");
  CHECK_THAT(error_of(text),
             StartsWith(at(text, "pressure = 0.0") + "[region.0] pressure = 0 must be > 0"));
}

TEST_CASE("gamma must exceed 1", "[scene][errors]") {
  const std::string text = k_minimal_scene + "\n[gas]\ngamma = 1\n";
  CHECK(line_of(text, "gamma") == 17);
  CHECK(error_of(text) == "a.toml:17: [gas] gamma = 1 must be > 1");
}

TEST_CASE("cells must be smaller than the domain and tile it", "[scene][errors]") {
  std::string text = replaced(k_minimal_scene, "cell_size = 0.1", "cell_size = 0.5");
  CHECK_THAT(error_of(text), StartsWith(at(text, "cell_size") + "[domain] cell_size = 0.5 is not "
                                                                "smaller than the y extent 0.5"));
  CHECK_THAT(error_of(text), Contains("cell size larger than the domain"));
  text = replaced(k_minimal_scene, "cell_size = 0.1", "cell_size = 0.3");
  CHECK_THAT(error_of(text), StartsWith(at(text, "cell_size") +
                                        "[domain] cell_size = 0.3 does not divide the x extent 1"));
  text = replaced(k_minimal_scene, "cell_size = 0.1", "cell_size = -0.1");
  CHECK_THAT(error_of(text),
             StartsWith(at(text, "cell_size") + "[domain] cell_size = -0.1 must be > 0"));
  text = replaced(k_minimal_scene, "x = [0, 1]", "x = [1, 0]");
  CHECK_THAT(error_of(text),
             StartsWith(at(text, "x = ") + "[domain] x = [1, 0] must have x_min < x_max"));
}

TEST_CASE("periodic boundaries come in pairs", "[scene][errors]") {
  std::string text = replaced(k_minimal_scene, "cell_size = 0.1",
                              "cell_size = 0.1\nboundary_x_low = \"periodic\"");
  CHECK_THAT(error_of(text), StartsWith(at(text, "boundary_x_low") +
                                        "[domain] boundary_x_low: periodic must be on both "
                                        "sides of the x axis"));
  text = replaced(k_minimal_scene, "cell_size = 0.1",
                  "cell_size = 0.1\nboundary = \"periodic\"\nboundary_y_high = \"reflect\"");
  CHECK_THAT(error_of(text), StartsWith(at(text, "boundary_y_high") + "[domain] boundary_y_high"));
  text = replaced(k_minimal_scene, "cell_size = 0.1", "cell_size = 0.1\nboundary = \"open\"");
  CHECK_THAT(error_of(text), StartsWith(at(text, "boundary =") + "[domain] boundary = \"open\" "
                                                                 "must be one of"));
}

TEST_CASE("a region gives pressure or energy, not both", "[scene][errors]") {
  std::string text = with_region(
      "shape = \"circle\"\ncenter = [0.5, 0.25]\nradius = 0.1\ndensity = 1\n"
      "pressure = 2\nenergy = 3\n");
  CHECK_THAT(error_of(text), StartsWith(at(text, "energy") +
                                        "[region.0] give either pressure or energy, not both"));
  text = with_region("shape = \"circle\"\ncenter = [0.5, 0.25]\nradius = 0.1\ndensity = 1\n");
  CHECK_THAT(error_of(text), StartsWith(at(text, "[[region]]") + "[region.0] missing required "
                                                                 "key 'pressure' (or 'energy')"));
}

TEST_CASE("keys of another shape are errors", "[scene][errors]") {
  std::string text = with_region(
      "shape = \"box\"\nbox = [0, 0.5, 0, 0.5]\nradius = 0.1\ndensity = 1\n"
      "pressure = 1\n");
  CHECK_THAT(error_of(text),
             StartsWith(at(text, "radius") + "[region.0] key 'radius' does not apply to shape = "
                                             "\"box\" (only to circle)"));
  text = with_region(
      "shape = \"half-plane\"\npoint = [0.5, 0]\nnormal = [1, 0]\ndensity = 1\n"
      "energy = 1\n");
  CHECK_THAT(error_of(text), StartsWith(at(text, "energy") + "[region.0] key 'energy' does not "
                                                             "apply to shape = \"half-plane\""));
  text = with_region("shape = \"ellipse\"\ndensity = 1\npressure = 1\n");
  CHECK_THAT(error_of(text), StartsWith(at(text, "ellipse") + "[region.0] shape = \"ellipse\" "
                                                              "must be one of: half-plane, box, "
                                                              "circle"));
  text = with_region(
      "shape = \"half-plane\"\npoint = [0.5, 0]\nnormal = [0, 0]\ndensity = 1\n"
      "pressure = 1\n");
  CHECK_THAT(error_of(text),
             StartsWith(at(text, "normal") + "[region.0] normal = [0, 0] must be non-zero"));
  text = with_region("shape = \"box\"\nbox = [0.5, 0.5, 0, 0.5]\ndensity = 1\npressure = 1\n");
  CHECK_THAT(error_of(text), StartsWith(at(text, "box =") + "[region.0] box = [0.5, 0.5, 0, 0.5] "
                                                            "must have x0 < x1 and y0 < y1"));
  text = with_region("shape = \"box\"\ndensity = 1\npressure = 1\n");
  CHECK_THAT(error_of(text),
             StartsWith(at(text, "[[region]]") + "[region.0] missing required key 'box'"));
}

TEST_CASE("other cross-checks", "[scene][errors]") {
  std::string text = replaced(k_minimal_scene, "name = \"minimal\"", "name = \"my run\"");
  CHECK_THAT(error_of(text), StartsWith(at(text, "my run") + "[scene] name = \"my run\" must use "
                                                             "only the characters"));
  text = k_minimal_scene + "[output]\ntimes = [0.05, 0.2]\n";
  CHECK_THAT(error_of(text),
             StartsWith(at(text, "times") + "[output] times[1] = 0.2 must be <= [time] end = 0.1"));
  text = k_minimal_scene + "[output]\ntimes = [0.0]\n";
  CHECK_THAT(error_of(text), StartsWith(at(text, "times") + "[output] times[0] = 0 must be > 0"));
  text = k_minimal_scene + "[reference]\nkind = \"riemann\"\nposition = 2\n";
  CHECK_THAT(error_of(text), StartsWith(at(text, "position") +
                                        "[reference] position = 2 must be inside the x range"));
  text = k_minimal_scene + "[fvm]\nflattening_z0 = 0.9\ncfl = 0\n";
  const std::string message = error_of(text);
  CHECK_THAT(message, Contains(at(text, "cfl") + "[fvm] cfl = 0 must be in (0, 1]"));
  // flattening_z1 is not given: the problem is located at the [fvm] header.
  CHECK_THAT(message, Contains(at(text, "[fvm]") +
                               "[fvm] flattening_z1 = 0.85 must be > flattening_z0 = 0.9"));
  // A hold at the thresholds themselves (or above) would keep every cell that ever had particles.
  text = k_minimal_scene + "[hybrid]\nhold_fraction = 1.0\n";
  CHECK_THAT(error_of(text), StartsWith(at(text, "hold_fraction") +
                                        "[hybrid] hold_fraction = 1 must be in [0, 1)"));
}

TEST_CASE("all problems are reported together, one per line", "[scene][errors]") {
  std::string text = replaced(k_minimal_scene, "density = 1.0", "density = 0");
  text = replaced(text, "[time]", "[gas]\ngamma = 0.5\n\n[time]");
  try {
    parse_scene(text, "a.toml");
    FAIL("parsed");
  } catch (const SceneError& e) {
    REQUIRE(e.problems().size() == 2);
    CHECK(e.problems()[0] == at(text, "gamma") + "[gas] gamma = 0.5 must be > 1");
    CHECK(e.problems()[1] == at(text, "density") + "[ambient] density = 0 must be > 0");
    CHECK(std::string(e.what()) == e.problems()[0] + "\n" + e.problems()[1]);
  }
}

TEST_CASE("bad overrides name the override", "[scene][errors]") {
  CHECK(error_of(k_minimal_scene, {"fvm.cfl=2"}) ==
        "--set fvm.cfl=2: [fvm] cfl = 2 must be in (0, 1]");
  CHECK(error_of(k_minimal_scene, {"domain.cell_size=\"a\""}) ==
        "--set domain.cell_size=\"a\": [domain] cell_size must be a real number, got string");
  CHECK(error_of(k_minimal_scene, {"fvm.cfll=0.5"}) ==
        "--set fvm.cfll=0.5: [fvm] unknown key 'cfll' (did you mean 'cfl'?)");
  CHECK(error_of(k_minimal_scene, {"fvm.cfl"}) ==
        "--set fvm.cfl: expected section.key=value or region.N.key=value");
  CHECK(error_of(k_minimal_scene, {"a.b.c=1"}) ==
        "--set a.b.c=1: expected section.key=value or region.N.key=value");
  CHECK(error_of(k_minimal_scene, {"gass.gamma=1.3"}) ==
        "--set gass.gamma=1.3: unknown section [gass] (did you mean [gas]?)");
  CHECK_THAT(error_of(k_minimal_scene, {"region.0.radius=1"}),
             StartsWith("--set region.0.radius=1: the scene has no [[region]] tables"));
  const std::string text = with_region(
      "shape = \"box\"\nbox = [0, 0.5, 0, 0.5]\ndensity = 1\n"
      "pressure = 1\n");
  CHECK(error_of(text, {"region.1.density=2"}) ==
        "--set region.1.density=2: there is no region 1 (the scene has 1, counted from 0)");
  CHECK(error_of(text, {"region.0.density=-2"}) ==
        "--set region.0.density=-2: [region.0] density = -2 must be > 0");
  CHECK_THAT(error_of(text, {"region.density=2"}),
             StartsWith("--set region.density=2: [[region]] holds several tables"));
  // Overrides re-serialise the whole table, whatever it holds (here a date).
  CHECK_THAT(error_of(k_minimal_scene + "[output]\nwhen = 1979-05-27T07:32:00Z\n", {"fvm.cfl=0.5"}),
             Contains("[output] unknown key 'when'"));
  // The file's own problems keep their file and line.
  const std::string bad = replaced(k_minimal_scene, "density = 1.0", "density = 0");
  CHECK(error_of(bad, {"fvm.cfl=2"}) == at(bad, "density") +
                                            "[ambient] density = 0 must be > 0\n"
                                            "--set fvm.cfl=2: [fvm] cfl = 2 must be in (0, 1]");
}

TEST_CASE("TOML syntax errors give toml++'s line and column", "[scene][errors]") {
  const std::string text = replaced(k_minimal_scene, "y = [0.0, 0.5]", "y = [0.0, 0.5");
  const std::string message = error_of(text);
  // toml++ notices the unclosed array at the start of the next line.
  CHECK_THAT(message, StartsWith("a.toml:" + std::to_string(line_of(text, "cell_size")) + ":1:"));
  CHECK_THAT(message, Contains("TOML syntax error"));
  const std::string text2 = k_minimal_scene + "[gas]\ngamma == 1.4\n";
  CHECK_THAT(error_of(text2), StartsWith("a.toml:" + std::to_string(line_of(text2, "gamma")) +
                                         ":8: TOML syntax error"));
  CHECK_THROWS_AS(load_scene("/nonexistent/scene.toml"), SceneError);
}

TEST_CASE("a domain with fewer cells across than ghost cells is refused", "[scene][errors]") {
  // 0.5 / 0.25 = 2 cells in y; the FVM fills 4 ghost cells from 4 interior cells.
  const std::string text = replaced(k_minimal_scene, "cell_size = 0.1", "cell_size = 0.25");
  CHECK_THAT(error_of(text), StartsWith(at(text, "cell_size") + "[domain] cell_size = 0.25 gives "
                                                                "2 cells across the domain"));
  CHECK_THAT(error_of(text), Contains("ghost_cells = 4"));
}
