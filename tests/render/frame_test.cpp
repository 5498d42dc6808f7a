// Frames through OpenGL (OSMesa; EGL too when this build has it): known cell values give the
// colour table's colours at the pixels over those cells, up the right way (row 0 of the PNG is
// the top of the domain); a log scale; a zoomed view; a particle lands on its pixel in its
// region colour; the title and colour bar put ink where they should; the particle legend stays
// off a shock tube's strip; the same input gives the same bytes; and a frame reads back from its
// PNG with its text chunks.
#include <catch2/catch.hpp>

#include "render/frame_decorations.hpp"
#include "render/frame_renderer.hpp"
#include "render/png_io.hpp"
#include "render_fixtures.hpp"

using namespace blast;
using namespace blast::render;
using blast::testing::plain_frame;
using blast::testing::TestGrid;
using blast::testing::TestParticles;

namespace {

/// A 4 x 2 grid over [0, 4] x [0, 2] whose cell (i, j) holds value i + 4 j, so that a linear
/// range [0, 7] maps cell k to the colour table entry round(k / 7 * 255).
TestGrid counting_grid() {
  return TestGrid(4, 2, 1.0, [](int i, int j) { return i + 4.0 * j; });
}

Frame render_with(GlBackend backend, const RenderControls& base, const TestGrid& grid,
                  const ParticleView* particles = nullptr) {
  RenderControls c = base;
  c.backend = backend;
  FrameRenderer renderer(c);
  Scene scene;
  scene.name = "test";
  return renderer.render({scene, grid.view(), grid.gas, particles, nullptr, 0.5, 7});
}

std::vector<GlBackend> backends() {
  std::vector<GlBackend> list{GlBackend::osmesa};
  if (egl_backend_available()) list.push_back(GlBackend::egl);
  return list;
}

}  // namespace

TEST_CASE("known cell values give known colours at known pixels", "[render]") {
  const TestGrid grid = counting_grid();
  RenderControls c = plain_frame(80, 40);  // 20 x 20 pixels per cell
  c.range = std::array<double, 2>{0.0, 7.0};
  c.colormap = ColormapName::viridis;
  const Colormap viridis(ColormapName::viridis);
  for (GlBackend backend : backends()) {
    INFO((backend == GlBackend::egl ? "EGL" : "OSMesa"));
    const Frame frame = render_with(backend, c, grid);
    REQUIRE(frame.image.width() == 80);
    for (int j = 0; j < 2; ++j) {
      for (int i = 0; i < 4; ++i) {
        const int value = i + 4 * j;
        const Rgba expected = viridis.table()[Colormap::index(value / 7.0)];
        // Cell (i, j) is columns 20 i .. 20 i + 19 and, y pointing up, rows counted from the
        // bottom of the image.
        const int x = 20 * i + 10, y = 40 - 1 - (20 * j + 10);
        INFO("cell " << i << ", " << j);
        CHECK(frame.image.at(x, y) == expected);
        CHECK(frame.image.at(20 * i, 40 - 1 - 20 * j) == expected);  // corner pixels
        CHECK(frame.image.at(20 * i + 19, 40 - 20 * (j + 1)) == expected);
      }
    }
  }
}

TEST_CASE("a log scale and a zoomed view", "[render]") {
  // Values 10^(i - 2) on a 5 x 1 grid: a log range [0.01, 100] puts them at t = i / 4.
  const TestGrid grid(5, 1, 1.0, [](int i, int) { return std::pow(10.0, i - 2); });
  RenderControls c = plain_frame(100, 20);
  c.scale = ColourScale::log;
  c.range = std::array<double, 2>{0.01, 100.0};
  c.colormap = ColormapName::grey;
  const Colormap grey(ColormapName::grey);
  const Frame frame = render_with(GlBackend::osmesa, c, grid);
  for (int i = 0; i < 5; ++i) {
    CHECK(frame.image.at(20 * i + 10, 10) == grey.table()[Colormap::index(i / 4.0)]);
  }
  // Zoom on cells 1 and 2: each now fills half of the image width.
  c.view = std::array<double, 4>{1.0, 3.0, 0.0, 1.0};
  c.width = 40;
  const Frame zoomed = render_with(GlBackend::osmesa, c, grid);
  CHECK(zoomed.image.at(5, 10) == grey.table()[Colormap::index(0.25)]);
  CHECK(zoomed.image.at(35, 10) == grey.table()[Colormap::index(0.5)]);
  // Outside the domain: the "outside" grey.
  c.view = std::array<double, 4>{-1.0, 1.0, 0.0, 1.0};
  const Frame beyond = render_with(GlBackend::osmesa, c, grid);
  CHECK(beyond.image.at(5, 10) == FieldPassInput{}.outside);
  CHECK(beyond.image.at(35, 10) == grey.table()[0]);
}

TEST_CASE("the automatic range comes from the first frame after t = 0 and stays", "[render]") {
  TestGrid grid = counting_grid();
  RenderControls c = plain_frame(80, 40);
  FrameRenderer renderer(c);
  Scene scene;
  const Frame initial = renderer.render({scene, grid.view(), grid.gas, nullptr, nullptr, 0.0, 0});
  CHECK(initial.scale.low == 0.0);
  CHECK(initial.scale.high == 7.0);  // its own range, not kept: initial states are often flat
  for (auto& v : grid.conserved.density) v *= 2.0;
  const Frame first = renderer.render({scene, grid.view(), grid.gas, nullptr, nullptr, 0.5, 1});
  CHECK(first.scale.high == 14.0);
  for (auto& v : grid.conserved.density) v *= 2.0;
  const Frame second = renderer.render({scene, grid.view(), grid.gas, nullptr, nullptr, 1.0, 2});
  CHECK(second.scale.high == 14.0);  // fixed: animations do not flicker
  c.auto_range = AutoRange::every_frame;
  FrameRenderer every(c);
  (void)every.render({scene, grid.view(), grid.gas, nullptr, nullptr, 0.0, 0});
  for (auto& v : grid.conserved.density) v *= 2.0;
  CHECK(every.render({scene, grid.view(), grid.gas, nullptr, nullptr, 1.0, 1}).scale.high ==
        56.0);  // every frame: the range follows the field
}

TEST_CASE("a particle lands on the right pixel with its region colour", "[render]") {
  const TestGrid grid(10, 10, 0.1, [](int, int) { return 1.0; });
  TestParticles p;
  p.add(0.255, 0.855, 0.01, 1.0, 0.005, ParticleRegion::boundary);  // pixel centre (25, 85)
  p.add(0.655, 0.155, 0.01, 1.0, 0.005, ParticleRegion::active);    // pixel centre (65, 15)
  const ParticleView view = p.view();
  RenderControls c = plain_frame(100, 100);
  c.range = std::array<double, 2>{0.0, 2.0};
  c.particle_mode = ParticleMode::points;
  c.point_size = 1;
  c.particle_opacity = 1.0;
  for (GlBackend backend : backends()) {
    const Frame frame = render_with(backend, c, grid, &view);
    // x = 0.255 is in pixel column 25; y = 0.855 in row 85 from the bottom, 14 from the top.
    CHECK(frame.image.at(25, 14) == Rgba{0, 220, 255, 255});
    CHECK(frame.image.at(65, 84) == Rgba{250, 250, 250, 255});
    const Rgba field = Colormap(ColormapName::viridis).at(0.5);
    CHECK(frame.image.at(24, 14) == field);
    CHECK(frame.image.at(25, 15) == field);
  }
  // Splats: the pixel under the particle carries its colour at the layer's opacity.
  c.particle_mode = ParticleMode::splat;
  c.particle_opacity = 0.5;
  p.h = {0.02, 0.02};
  const ParticleView splatted = p.view();
  const Frame frame = render_with(GlBackend::osmesa, c, grid, &splatted);
  const Rgba under = frame.image.at(25, 14), field = Colormap(ColormapName::viridis).at(0.5);
  CHECK(std::abs(under.g - (field.g + 220) / 2) <= 2);
  CHECK(std::abs(under.b - (field.b + 255) / 2) <= 2);
  CHECK(frame.image.at(5, 50) == field);  // far from both
}

TEST_CASE("without a grid the particles are the picture, coloured by the field", "[render]") {
  Scene scene;
  scene.domain = {0.0, 1.0, 0.0, 1.0, 0.1};
  TestParticles p;
  p.add(0.255, 0.855, 0.01, 2.0, 0.005);  // density 2 at pixel (25, 14 from the top)
  p.add(0.655, 0.155, 0.01, 4.0, 0.005);  // density 4 at pixel (65, 84)
  const ParticleView view = p.view();
  RenderControls c = plain_frame(100, 100);
  c.particle_mode = ParticleMode::points;
  c.point_size = 1;
  FrameRenderer renderer(c);  // particles = "region" by default: replaced by the field
  const IdealGas gas;
  const Frame& frame = renderer.render({scene, std::nullopt, gas, &view, nullptr, 0.5, 3});
  CHECK(frame.scale.low == Approx(2.0).epsilon(1e-6));  // the range of the particles
  CHECK(frame.scale.high == Approx(4.0).epsilon(1e-6));
  const Colormap viridis(ColormapName::viridis);
  CHECK(frame.image.at(25, 14) == viridis.table()[0]);  // opaque, whatever the opacity key
  CHECK(frame.image.at(65, 84) == viridis.table()[255]);
  CHECK(frame.image.at(5, 50) == FieldPassInput{}.outside);  // no grid: nothing under them
}

TEST_CASE("the colour bar and the title put ink where expected", "[render]") {
  const TestGrid grid = counting_grid();
  RenderControls c;
  c.frames = true;
  c.width = 400;
  c.height = 240;
  c.range = std::array<double, 2>{0.0, 7.0};
  FrameRenderer renderer(c);
  Scene scene;
  scene.name = "ink";
  const Frame frame = renderer.render({scene, grid.view(), grid.gas, nullptr, nullptr, 0.5, 7});
  const Font font = open_font(frame_font_size(c.width, c.height));
  const FrameLayout layout = frame_layout({c.width,
                                           c.height,
                                           {0.0, 4.0, 0.0, 2.0},
                                           true,
                                           true,
                                           &font,
                                           {"0", "1", "2", "3", "4", "5", "6", "7"}});
  auto ink = [&](const PixelRect& r) {
    int count = 0;
    for (int y = r.y; y < r.y + r.height; ++y) {
      for (int x = r.x; x < r.x + r.width; ++x)
        count += !(frame.image.at(x, y) == k_frame_background);
    }
    return count;
  };
  // The title band above the plot holds text; the margins are background.
  CHECK(ink({0, 0, c.width, layout.plot.y}) > 100);
  CHECK(ink({0, layout.plot.y + layout.plot.height + 1, layout.plot.x, 2}) == 0);
  // The strip shows the colour table, high values at the top.
  const Colormap viridis(ColormapName::viridis);
  const PixelRect& bar = layout.colour_bar;
  CHECK(frame.image.at(bar.x + bar.width / 2, bar.y) == viridis.table()[255]);
  CHECK(frame.image.at(bar.x + bar.width / 2, bar.y + bar.height - 1) == viridis.table()[0]);
  // Tick labels to its right.
  CHECK(ink({bar.x + bar.width + 4, bar.y, c.width - bar.x - bar.width - 4, bar.height}) > 100);
  // The plot itself holds the field.
  CHECK(frame.image.at(layout.plot.x + 2, layout.plot.y + layout.plot.height - 2) ==
        viridis.table()[0]);
}

TEST_CASE("rendering is deterministic and frames keep their provenance", "[render]") {
  const TestGrid grid = counting_grid();
  TestParticles p;
  for (int k = 0; k < 500; ++k) {
    p.add(0.2 + 0.007 * k, 1.0 + 0.5 * std::sin(0.1 * k), 0.001, 1.0, 0.05,
          static_cast<ParticleRegion>(1 + k % 3));
  }
  const ParticleView view = p.view();
  RenderControls c;
  c.frames = true;
  c.width = 256;
  c.height = 160;
  const Frame a = render_with(GlBackend::osmesa, c, grid, &view);
  const Frame b = render_with(GlBackend::osmesa, c, grid, &view);
  CHECK(a.image == b.image);
  const PngOptions options{1, {{"Title", a.title}, {"Step", "7"}}};
  CHECK(encode_png(a.image, options) == encode_png(b.image, options));
  const auto folder = blast::testing::fresh_folder("frame");
  write_png(folder / "density_000007.png", a.image, options);
  const PngFile back = read_png(folder / "density_000007.png");
  CHECK(back.image == a.image);
  REQUIRE(back.find_text("Title"));
  CHECK(back.find_text("Title")->find("t = 0.5") != std::string::npos);
}

TEST_CASE("the particle legend sits inside a tall plot and below a strip with room under it",
          "[render]") {
  const Font font = open_font(14);
  const std::vector<LegendEntry> entries = {{"active", {250, 250, 250, 255}},
                                            {"boundary", {0, 220, 255, 255}}};
  auto swatch_rows = [](const Image& image) {
    std::vector<int> rows;
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x) {
        if (image.at(x, y) == Rgba{0, 220, 255, 255}) {
          rows.push_back(y);
          break;
        }
      }
    }
    return rows;
  };
  const PixelRect tall{10, 20, 380, 260};
  Image a(400, 300, k_frame_background);
  draw_legend(a, tall, font, entries);
  REQUIRE(!swatch_rows(a).empty());
  CHECK(swatch_rows(a).front() >= tall.y);
  CHECK(swatch_rows(a).back() < tall.y + tall.height);
  // A strip 20 pixels high: the row of entries goes under it, the strip keeps its pixels.
  const PixelRect strip{10, 20, 380, 20};
  Image b(400, 300, k_frame_background);
  draw_legend(b, strip, font, entries);
  REQUIRE(!swatch_rows(b).empty());
  CHECK(swatch_rows(b).front() >= strip.y + strip.height);
  int covered = 0;
  for (int y = strip.y; y < strip.y + strip.height; ++y) {
    for (int x = strip.x; x < strip.x + strip.width; ++x)
      covered += !(b.at(x, y) == k_frame_background);
  }
  CHECK(covered == 0);
  // With no room under the strip, along its bottom inside.
  Image c(400, 42, k_frame_background);
  draw_legend(c, strip, font, entries);
  REQUIRE(!swatch_rows(c).empty());
  CHECK(swatch_rows(c).back() < strip.y + strip.height);
}
