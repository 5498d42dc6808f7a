// Text: the embedded font has every printable glyph and draws where it is told; DejaVu Sans is
// found through FreeType when installed (fonts-dejavu-core) and its metrics are sane; vertical
// text lands in its column.
#include <catch2/catch.hpp>

#include "render/text/font.hpp"
#include "render/text/text_painter.hpp"

using namespace blast::render;

namespace {

/// The bounding box of pixels that differ from the background.
PixelRect ink_box(const Image& image, Rgba background) {
  int x0 = image.width(), y0 = image.height(), x1 = -1, y1 = -1;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (image.at(x, y) == background) continue;
      x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    }
  }
  return x1 < 0 ? PixelRect{} : PixelRect{x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

void check_font_draws(const Font& font) {
  const Rgba paper{0, 0, 0, 255};
  Image image(300, 60, paper);
  draw_text(image, font, "t = 1.5e-3 Ag", 10, 40, {255, 255, 255, 255});
  const PixelRect box = ink_box(image, paper);
  CHECK(box.width > 0);
  CHECK(box.x >= 10);
  CHECK(box.x <= 14);
  CHECK(box.y >= 40 - font.ascender());
  CHECK(box.y + box.height <= 40 + font.descender() + 1);
  CHECK(box.width <= text_width(font, "t = 1.5e-3 Ag"));
}

}  // namespace

TEST_CASE("the embedded font draws every printable character", "[render]") {
  const Font font = embedded_font(16);
  CHECK(font.pixel_size() == 16);
  CHECK(font.description().find("embedded") != std::string::npos);
  for (char c = '!'; c <= '~'; ++c) {
    const Glyph& g = font.glyph(c);
    INFO(c);
    CHECK(std::count_if(g.coverage.begin(), g.coverage.end(), [](auto v) { return v > 0; }) > 0);
  }
  CHECK(&font.glyph('\x01') == &font.glyph('?'));
  check_font_draws(font);
}

TEST_CASE("DejaVu Sans through FreeType, when installed", "[render]") {
  const auto path = find_dejavu_sans();
  if (path.empty()) {
    WARN("DejaVuSans.ttf not found (fonts-dejavu-core); frames use the embedded font");
    CHECK(open_font(16).description().find("embedded") != std::string::npos);
    return;
  }
  const Font font = freetype_font(path, 16);
  CHECK(font.description().find("DejaVu Sans") != std::string::npos);
  CHECK(font.ascender() >= 12);
  CHECK(font.ascender() <= 18);
  CHECK(font.glyph('M').advance > font.glyph('i').advance);  // proportional
  check_font_draws(font);
  CHECK_THROWS_AS(freetype_font("/nonexistent.ttf", 16), std::runtime_error);
}

TEST_CASE("vertical text reads upwards in its column", "[render]") {
  const Font font = embedded_font(8);
  const Rgba paper{255, 255, 255, 255};
  Image image(40, 200, paper);
  draw_text_vertical(image, font, "pressure", 20, 100, {0, 0, 0, 255});
  const PixelRect box = ink_box(image, paper);
  CHECK(box.x >= 20 - font.ascender());
  CHECK(box.x + box.width <= 20 + font.descender() + 1);
  Image across(200, 40, paper);
  draw_text(across, font, "pressure", 10, 20, {0, 0, 0, 255});
  CHECK(box.height == ink_box(across, paper).width);  // the same text, turned
  CHECK(box.width == ink_box(across, paper).height);
  CHECK(std::abs(box.y + box.height / 2 - 100) <= 2);
}

TEST_CASE("text too wide for its place is shortened with an ellipsis", "[render]") {
  const Font font = embedded_font(8);
  CHECK(fit_text(font, "short", 100) == "short");
  const std::string fitted = fit_text(font, "a title much too long for the frame", 100);
  CHECK(fitted.ends_with("..."));
  CHECK(text_width(font, fitted) <= 100);
  CHECK(fitted.starts_with("a title"));
}
