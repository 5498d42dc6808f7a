// The scene parser on valid input: values and defaults, overrides, the resolved TOML round trip
// and the generated reference.
#include <toml++/toml.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "fvm/fvm_params.hpp"
#include "scene/param_spec.hpp"
#include "scene/scene_help.hpp"
#include "scene_test_util.hpp"

using namespace blast;
using namespace blast::test;
using Catch::Contains;

namespace {

/// A scene using every section and every region shape.
const std::string k_full_scene = R"(# a test scene
[scene]
name = "full_test-1.0"
description = "every section"
method = "fvm"

[domain]
x = [-1.0, 1.0]
y = [0.0, 0.5]
cell_size = 0.05
boundary = "reflect"
boundary_x_low = "periodic"
boundary_x_high = "periodic"

[gas]
gamma = 1.67

[ambient]
density = 1.0
velocity_x = 0.5
pressure = 0.1

[[region]]
shape = "half-plane"
point = [0.0, 0.0]
normal = [3.0, 4.0]
density = 0.125
pressure = 0.01

[[region]]
shape = "box"
box = [-0.5, 0.5, 0.1, 0.2]
density = 2
velocity_y = -1
pressure = 3
subsamples = 4

[[region]]
shape = "circle"
center = [0.25, 0.25]
radius = 0.1
density = 10.0
energy = 2.0

[fvm]
riemann = "exact"
limiter = "mc"
cfl = 0.4
flattening = false
artificial_viscosity = 0

[time]
end = 0.5
max_steps = 100
fixed_dt = 1e-4

[output]
directory = "out"
interval = 0.1
times = [0.3, 0.1, 0.5]
progress = false

[probes]
center = [0.1, 0.2]
every_steps = 5

[reference]
kind = "riemann"
direction = "x"
position = 0.25
)";

Scene without_source(Scene s) {
  s.source_path.clear();
  s.source_text.clear();
  return s;
}

}  // namespace

TEST_CASE("a minimal scene gets the documented defaults", "[scene]") {
  const Scene s = parse_scene(k_minimal_scene, "minimal.toml");
  CHECK(s.name == "minimal");
  CHECK(s.description.empty());
  CHECK(s.method == Method::fvm);
  CHECK(s.source_path == "minimal.toml");
  CHECK(s.source_text == k_minimal_scene);
  CHECK(s.domain.x_min == 0.0);
  CHECK(s.domain.x_max == 1.0);  // integers are accepted where reals are expected
  CHECK(s.domain.y_max == 0.5);
  CHECK(s.domain.cells_x() == 10);
  CHECK(s.domain.cells_y() == 5);
  for (BoundaryKind b : s.domain.boundary) CHECK(b == BoundaryKind::outflow);
  CHECK(s.gamma == 1.4);
  CHECK(s.ambient == GasState{1.0, 0.0, 0.0, 1.0});
  CHECK(s.regions.empty());
  // The spec defaults agree with the defaults of the model structs.
  CHECK(s.fvm == FvmParams{});
  CHECK(s.time.end_time == 0.1);
  CHECK(s.time.max_steps == TimeControls{}.max_steps);
  CHECK(!s.time.fixed_dt);
  CHECK(s.output == OutputControls{});
  CHECK(s.probes.enabled);
  CHECK(s.probes.every_steps == 1);
  REQUIRE(s.probes.center);
  CHECK(*s.probes.center == std::array<double, 2>{0.5, 0.25});  // the domain centre
  CHECK(s.reference == Reference{});
}

TEST_CASE("a full scene parses to the expected values", "[scene]") {
  const Scene s = parse_scene(k_full_scene, "full.toml");
  CHECK(s.name == "full_test-1.0");
  CHECK(s.domain.cells_x() == 40);
  CHECK(s.domain.cells_y() == 10);
  CHECK(s.domain.boundary == std::array{BoundaryKind::periodic, BoundaryKind::periodic,
                                        BoundaryKind::reflect, BoundaryKind::reflect});
  CHECK(s.gamma == 1.67);
  CHECK(s.ambient.velocity_x == 0.5);
  REQUIRE(s.regions.size() == 3);
  const Region& plane = s.regions[0];
  CHECK(plane.shape == RegionShape::half_plane);
  CHECK(plane.normal[0] == Approx(0.6));  // normalised
  CHECK(plane.normal[1] == Approx(0.8));
  CHECK(plane.state.pressure == 0.01);
  CHECK(plane.subsamples == 8);
  const Region& box = s.regions[1];
  CHECK(box.shape == RegionShape::box);
  CHECK(box.box == std::array{-0.5, 0.5, 0.1, 0.2});
  CHECK(box.state == GasState{2.0, 0.0, -1.0, 3.0});
  CHECK(box.subsamples == 4);
  const Region& charge = s.regions[2];
  CHECK(charge.shape == RegionShape::circle);
  CHECK(charge.radius == 0.1);
  REQUIRE(charge.energy);
  CHECK(*charge.energy == 2.0);
  CHECK(charge.state.pressure == Approx(0.67 * 2.0 / (std::numbers::pi * 0.01)));
  CHECK(s.fvm.riemann == RiemannSolverKind::exact);
  CHECK(s.fvm.limiter == SlopeLimiter::mc);
  CHECK(s.fvm.cfl == 0.4);
  CHECK(!s.fvm.flattening);
  CHECK(s.fvm.artificial_viscosity == 0.0);
  CHECK(s.fvm.ghost_cells == 4);
  CHECK(s.time.max_steps == 100);
  CHECK(s.time.fixed_dt == 1e-4);
  CHECK(s.output.directory == "out");
  CHECK(s.output.interval == 0.1);
  CHECK(s.output.times == std::vector{0.1, 0.3, 0.5});  // sorted
  CHECK(!s.output.progress);
  CHECK(*s.probes.center == std::array{0.1, 0.2});
  CHECK(s.probes.every_steps == 5);
  CHECK(s.reference.kind == ReferenceKind::riemann);
  CHECK(s.reference.position == 0.25);
}

TEST_CASE("the probe centre defaults to the first circle", "[scene]") {
  const std::string text = replaced(k_full_scene, "center = [0.1, 0.2]\n", "");
  CHECK(*parse_scene(text, "a.toml").probes.center == std::array{0.25, 0.25});
}

TEST_CASE("overrides change values and the recorded source text", "[scene][overrides]") {
  const Scene base = parse_scene(k_full_scene, "full.toml");
  const Scene s = parse_scene(
      k_full_scene, "full.toml",
      {"fvm.cfl=0.5", "fvm.riemann=hllc", "fvm.limiter=\"mc4\"", "region.2.radius = 0.2",
       "gas.gamma=1.4", "time.end=1", "probes.every_steps=3", "scene.name=renamed"});
  CHECK(s.fvm.cfl == 0.5);
  CHECK(s.fvm.riemann == RiemannSolverKind::hllc);
  CHECK(s.fvm.limiter == SlopeLimiter::mc_fourth_order);
  CHECK(s.regions[2].radius == 0.2);
  CHECK(s.regions[2].state.pressure == Approx(0.4 * 2.0 / (std::numbers::pi * 0.04)));
  CHECK(s.gamma == 1.4);
  CHECK(s.time.end_time == 1.0);
  CHECK(s.probes.every_steps == 3);
  CHECK(s.name == "renamed");
  CHECK(s.fvm.flattening == base.fvm.flattening);
  CHECK(s.source_text != k_full_scene);
  CHECK_THAT(s.source_text, Contains("cfl = 0.5"));
  CHECK_THAT(s.source_text, Contains("renamed"));
  // The recorded text is the scene that ran: it parses to the same scene.
  CHECK(without_source(parse_scene(s.source_text, "copy.toml")) == without_source(s));
}

TEST_CASE("an override may add a section the file does not have", "[scene][overrides]") {
  const Scene s = parse_scene(k_minimal_scene, "a.toml", {"gas.gamma=1.3", "fvm.flattening=false"});
  CHECK(s.gamma == 1.3);
  CHECK(!s.fvm.flattening);
  CHECK_THAT(s.source_text, Contains("[gas]"));
}

TEST_CASE("the resolved scene lists every key and re-parses to the same scene", "[scene]") {
  for (const std::string& text : {k_minimal_scene, k_full_scene}) {
    const Scene s = parse_scene(text, "a.toml");
    const std::string resolved = resolved_scene_toml(s);
    INFO(resolved);
    CHECK(without_source(parse_scene(resolved, "resolved.toml")) == without_source(s));
    for (const auto& section : scene_sections()) {
      if (section.is_array_of_tables) continue;
      CHECK_THAT(resolved, Contains(section.header() + "\n"));
      for (const auto& p : section.params) {
        bool listed = resolved.find("\n" + p.key + " = ") != std::string::npos ||
                      resolved.find("\n# " + p.key + ": unset") != std::string::npos;
        CHECK(listed);
      }
    }
  }
  const std::string resolved = resolved_scene_toml(parse_scene(k_full_scene, "a.toml"));
  CHECK_THAT(resolved, Contains("[[region]]\nshape = \"circle\""));
  CHECK_THAT(resolved, Contains("energy = 2.0"));
  CHECK_THAT(resolved, Contains("cfl = 0.4\n"));
  CHECK_THAT(resolved, Contains("fixed_dt = 1e-04\n"));
}

TEST_CASE("the scene reference documents every key of every section", "[scene][help]") {
  const std::string text = scene_reference_text();
  const std::string markdown = scene_reference_markdown();
  for (const auto& section : scene_sections()) {
    CHECK_THAT(text, Contains(section.header()));
    CHECK_THAT(markdown, Contains("### `" + section.header()));
    for (const auto& p : section.params) {
      CHECK_THAT(text, Contains("  " + p.key + " "));
      CHECK_THAT(markdown, Contains("| `" + p.key + "` |"));
      CHECK(!p.doc.empty());
      CHECK(!p.unit.empty());
    }
  }
  CHECK_THAT(text, Contains("dimensionless"));
  CHECK_THAT(text, Contains("one of: hllc, exact"));
  CHECK_THAT(text, Contains("in (0, 1]"));
}

TEST_CASE("the section registry is consistent", "[scene][help]") {
  const auto& sections = scene_sections();
  std::vector<std::string> names;
  for (const auto& s : sections) names.push_back(s.name);
  CHECK(names == std::vector<std::string>{"scene", "domain", "domain_growth", "gas", "ambient", "region", "fvm",
                                          "sph", "hybrid", "time", "timestep", "output", "probes", "states", "reference",
                                          "render", "lineout"});
  CHECK(find_section("fvm") != nullptr);
  CHECK(find_section("fvm")->find("cfl")->default_text == "0.8");
  CHECK(closest_match("cell_sise", {"x", "cell_size"}) == std::optional<std::string>("cell_size"));
  CHECK(!closest_match("zzzzzz", {"x", "cell_size"}));
  // Every literal default parses as TOML (the reader relies on it).
  for (const auto& s : sections) {
    for (const auto& p : s.params) {
      if (p.required() || p.unset_by_default()) continue;
      INFO(s.name << "." << p.key);
      CHECK_NOTHROW(toml::parse("v = " + p.default_text));
    }
  }
}
