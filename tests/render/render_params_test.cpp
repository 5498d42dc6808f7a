// The [render] and [[lineout]] scene sections: defaults equal the struct defaults, values are
// read, the resolved scene reads back to the same scene, mistakes are errors that name the key,
// and unnamed lineouts get distinct names.
#include "scene/render_params.hpp"

#include <catch2/catch.hpp>

#include "scene/scene_parser.hpp"

using namespace blast;

namespace {

const std::string k_base = R"(
[scene]
name = "render-keys"
[domain]
x = [0.0, 1.0]
y = [0.0, 0.5]
cell_size = 0.05
[ambient]
density = 1.0
pressure = 1.0
[time]
end = 0.1
)";

std::string problems_of(const std::string& text) {
  try {
    parse_scene(text, "test.toml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("render and lineout defaults match the structs", "[render]") {
  const Scene scene = parse_scene(k_base, "test.toml");
  CHECK(scene.render == RenderControls{});
  CHECK(scene.lineouts.empty());
  const Scene with_line = parse_scene(k_base + R"(
[[lineout]]
start = [0.0, 0.25]
end = [1.0, 0.25]
)",
                                      "test.toml");
  REQUIRE(with_line.lineouts.size() == 1);
  Lineout expected;
  expected.name = "density";
  expected.start = {0.0, 0.25};
  expected.end = {1.0, 0.25};
  CHECK(with_line.lineouts[0] == expected);
}

TEST_CASE("render keys are read and survive the resolved scene", "[render]") {
  const Scene scene = parse_scene(k_base + R"(
[render]
frames = true
field = "pressure"
scale = "log"
range = [0.1, 10.0]
colormap = "inferno_r"
width = 640
height = 320
view = [0.25, 0.75, 0.0, 0.25]
particles = "field"
particle_mode = "points"
point_size = 3
cell_overlay = true
backend = "osmesa"
png_compression = 6

[[lineout]]
start = [0.0, 0.25]
end = [1.0, 0.25]
log = true

[[lineout]]
name = "diagonal"
start = [0.0, 0.0]
end = [1.0, 0.5]
field = "speed"
samples = 100
particle_distance = 0.02

[[lineout]]
start = [0.5, 0.0]
end = [0.5, 0.5]
)",
                                  "test.toml");
  const RenderControls& r = scene.render;
  CHECK(r.frames);
  CHECK(r.field == RenderField::pressure);
  CHECK(r.scale == ColourScale::log);
  CHECK(r.range == std::array<double, 2>{0.1, 10.0});
  CHECK(r.colormap == ColormapName::inferno);
  CHECK(r.colormap_reversed);
  CHECK(r.width == 640);
  CHECK(r.view == std::array<double, 4>{0.25, 0.75, 0.0, 0.25});
  CHECK(r.particles == ParticleColouring::field);
  CHECK(r.particle_mode == ParticleMode::points);
  CHECK(r.cell_overlay);
  CHECK(r.backend == GlBackend::osmesa);
  CHECK(r.png_compression == 6);
  REQUIRE(scene.lineouts.size() == 3);
  CHECK(scene.lineouts[0].name == "density-0");  // two unnamed density lineouts: numbered
  CHECK(scene.lineouts[0].log_axis);
  CHECK(scene.lineouts[1].name == "diagonal");
  CHECK(scene.lineouts[1].field == RenderField::speed);
  CHECK(scene.lineouts[1].samples == 100);
  CHECK(scene.lineouts[1].particle_distance == 0.02);
  CHECK(scene.lineouts[2].name == "density-2");

  Scene again = parse_scene(resolved_scene_toml(scene), "resolved.toml");
  again.source_path = scene.source_path;
  again.source_text = scene.source_text;
  CHECK(again == scene);
}

TEST_CASE("render mistakes are errors naming the key", "[render]") {
  CHECK_THAT(problems_of(k_base + "[render]\nrange = [2.0, 1.0]\n"),
             Catch::Contains("[render] range = [2, 1] must have low < high"));
  CHECK_THAT(problems_of(k_base + "[render]\nscale = \"log\"\nrange = [0.0, 1.0]\n"),
             Catch::Contains("must have low > 0 with scale = \"log\""));
  CHECK_THAT(problems_of(k_base + "[render]\nview = [2.0, 3.0, 0.0, 1.0]\n"),
             Catch::Contains("view does not overlap the domain"));
  CHECK_THAT(problems_of(k_base + "[render]\nfield = \"schlieren\"\nparticles = \"field\"\n"),
             Catch::Contains("cannot colour particles by schlieren"));
  CHECK_THAT(problems_of(k_base + "[render]\nframe = true\n"),
             Catch::Contains("test.toml:14: [render] unknown key 'frame' (did you mean"));
  CHECK_THAT(problems_of(k_base + "[render]\ncolormap = \"jet\"\n"), Catch::Contains("colormap"));
  CHECK_THAT(problems_of(k_base + "[render]\nwidth = 10\n"), Catch::Contains("width"));
  CHECK_THAT(problems_of(k_base + "[[lineout]]\nstart = [0.0, 0.0]\nend = [0.0, 0.0]\n"),
             Catch::Contains("segment of non-zero length"));
  CHECK_THAT(problems_of(k_base + "[[lineout]]\nstart = [2.0, 2.0]\nend = [3.0, 2.0]\n"),
             Catch::Contains("lies outside the domain"));
  CHECK_THAT(problems_of(k_base + "[[lineout]]\nstart = [0.0, 0.0]\n"),
             Catch::Contains("[lineout.0] missing required key 'end'"));
  CHECK_THAT(problems_of(k_base + "[[lineout]]\nname = \"a b\"\nstart = [0.0, 0.0]\n"
                                  "end = [1.0, 0.0]\n"),
             Catch::Contains("must use only the characters"));
}
