// PNG files: a round trip through libpng keeps every pixel (RGB for opaque images, RGBA
// otherwise), the text chunks come back (short and long, compressed ones), encoding is
// deterministic, and bad keys are refused.
#include <catch2/catch.hpp>

#include "render/png_io.hpp"
#include "render_fixtures.hpp"

using namespace blast;
using namespace blast::render;

namespace {

Image pattern(int w, int h, bool opaque) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      image.set(x, y,
                {static_cast<std::uint8_t>(x * 7), static_cast<std::uint8_t>(y * 13),
                 static_cast<std::uint8_t>((x * y) & 255),
                 static_cast<std::uint8_t>(opaque ? 255 : (x + y) & 255)});
    }
  }
  return image;
}

}  // namespace

TEST_CASE("PNG round trip keeps pixels and text chunks", "[render]") {
  const auto folder = blast::testing::fresh_folder("png");
  for (bool opaque : {true, false}) {
    const Image image = pattern(37, 23, opaque);  // odd sizes: no row-alignment luck
    const std::string scene(3000, 'x');           // long: stored compressed
    const PngOptions options{6, {{"Title", "a frame"}, {"Step", "42"}, {"Scene", scene}}};
    const auto path = folder / (opaque ? "opaque.png" : "alpha.png");
    write_png(path, image, options);
    const PngFile back = read_png(path);
    CHECK(back.image == image);
    REQUIRE(back.find_text("Title"));
    CHECK(*back.find_text("Title") == "a frame");
    CHECK(*back.find_text("Step") == "42");
    REQUIRE(back.find_text("Scene"));
    CHECK(*back.find_text("Scene") == scene);
    CHECK(back.find_text("Nothing") == nullptr);
  }
  // No temporary files are left behind.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(folder)) {
    CHECK(e.path().extension() == ".png");
    ++files;
  }
  CHECK(files == 2);
}

TEST_CASE("PNG encoding is deterministic and checks its input", "[render]") {
  const Image image = pattern(64, 64, true);
  const PngOptions options{1, {{"Title", "x"}}};
  CHECK(encode_png(image, options) == encode_png(image, options));
  CHECK(encode_png(image, {9, {}}).size() <= encode_png(image, {0, {}}).size());
  CHECK_THROWS_AS(encode_png(image, {10, {}}), std::invalid_argument);
  CHECK_THROWS_AS(encode_png(image, {1, {{"", "empty key"}}}), std::invalid_argument);
  CHECK_THROWS_AS(encode_png(image, {1, {{std::string(80, 'k'), "long key"}}}),
                  std::invalid_argument);
  CHECK_THROWS_AS(read_png("/nonexistent/frame.png"), std::runtime_error);
}
