// See text_painter.hpp.
#include "render/text/text_painter.hpp"

namespace blast::render {

int text_width(const Font& font, std::string_view text) {
  int width = 0;
  for (char c : text) width += font.glyph(c).advance;
  return width;
}

std::string fit_text(const Font& font, std::string_view text, int max_width) {
  if (text_width(font, text) <= max_width) return std::string(text);
  const int room = max_width - text_width(font, "...");
  std::string fitted;
  int width = 0;
  for (char c : text) {
    width += font.glyph(c).advance;
    if (width > room) break;
    fitted += c;
  }
  return fitted + "...";
}

void draw_text(Image& image, const Font& font, std::string_view text, int x, int baseline,
               Rgba colour, Align align) {
  const int width = text_width(font, text);
  int pen = align == Align::left ? x : align == Align::centre ? x - width / 2 : x - width;
  for (char c : text) {
    const Glyph& g = font.glyph(c);
    for (int row = 0; row < g.height; ++row) {
      for (int col = 0; col < g.width; ++col) {
        const std::uint8_t cover = g.coverage[static_cast<std::size_t>(row) * g.width + col];
        if (cover) image.blend(pen + g.left + col, baseline - g.top + row, colour, cover / 255.0f);
      }
    }
    pen += g.advance;
  }
}

void draw_text_vertical(Image& image, const Font& font, std::string_view text, int baseline,
                        int y_centre, Rgba colour) {
  // Rotating anticlockwise maps the glyph's (col, row-above-baseline) to (x = baseline - up,
  // y = pen - col), the pen running upwards from the bottom end of the text.
  int pen = y_centre + text_width(font, text) / 2;
  for (char c : text) {
    const Glyph& g = font.glyph(c);
    for (int row = 0; row < g.height; ++row) {
      for (int col = 0; col < g.width; ++col) {
        const std::uint8_t cover = g.coverage[static_cast<std::size_t>(row) * g.width + col];
        const int up = g.top - row;  // pixels above the baseline
        if (cover) image.blend(baseline - up, pen - g.left - col, colour, cover / 255.0f);
      }
    }
    pen -= g.advance;
  }
}

}  // namespace blast::render
