// See frame_decorations.hpp.
#include "render/frame_decorations.hpp"

#include <algorithm>
#include <cmath>

#include "render/text/text_painter.hpp"

namespace blast::render {

std::vector<Tick> colour_bar_ticks(const ColourScaleMap& scale) {
  return scale.scale == ColourScale::log ? log_ticks(scale.low, scale.high, 6)
                                         : linear_ticks(scale.low, scale.high, 6);
}

void draw_title(Image& image, const FrameLayout& layout, const Font& font, std::string_view text) {
  draw_text(image, font, fit_text(font, text, image.width() - 2 * layout.margin), layout.margin,
            layout.title_baseline, k_frame_text);
}

void draw_colour_bar(Image& image, const FrameLayout& layout, const Font& font,
                     const Colormap& colormap, const ColourScaleMap& scale,
                     const std::vector<Tick>& ticks, std::string_view label) {
  const PixelRect& bar = layout.colour_bar;
  if (bar.width <= 0 || bar.height <= 1) return;
  // The strip: row r shows t = 1 - r / (height - 1): the top row is the highest entry, the
  // bottom row the lowest, as the ticks are placed.
  for (int r = 0; r < bar.height; ++r) {
    const Rgba c = colormap.at(1.0 - static_cast<double>(r) / (bar.height - 1));
    image.fill({bar.x, bar.y + r, bar.width, 1}, c);
  }
  const Rgba edge = k_frame_text;
  image.fill({bar.x - 1, bar.y - 1, bar.width + 2, 1}, edge);
  image.fill({bar.x - 1, bar.y + bar.height, bar.width + 2, 1}, edge);
  image.fill({bar.x - 1, bar.y, 1, bar.height}, edge);
  image.fill({bar.x + bar.width, bar.y, 1, bar.height}, edge);

  const int tick_length = std::max(3, font.pixel_size() / 3);
  const int label_x = bar.x + bar.width + tick_length + 3;
  int widest = 0;
  for (const Tick& tick : ticks) {
    const double t = scale.position(tick.value);
    if (!(t >= -1e-9 && t <= 1.0 + 1e-9)) continue;
    const int y = bar.y + static_cast<int>(std::lround((1.0 - t) * (bar.height - 1)));
    image.fill({bar.x + bar.width, y, tick_length, 1}, edge);
    // Digits are about 0.7 of the ascender tall: centre them on the tick.
    const int baseline = y + static_cast<int>(std::lround(0.36 * font.ascender()));
    draw_text(image, font, tick.label, label_x, baseline, k_frame_text);
    widest = std::max(widest, text_width(font, tick.label));
  }
  const int label_baseline = label_x + widest + layout.margin + font.ascender();
  draw_text_vertical(image, font, label, label_baseline, bar.y + bar.height / 2, k_frame_text);
}

void draw_legend(Image& image, const PixelRect& plot, const Font& font,
                 const std::vector<LegendEntry>& entries) {
  if (entries.empty()) return;
  const int pad = std::max(3, font.pixel_size() / 3);
  const int swatch = std::max(6, font.ascender() - 2);
  const int row = font.line_height() + pad / 2;
  int widest = 0;
  for (const auto& e : entries) widest = std::max(widest, text_width(font, e.label));
  // A column of entries in the plot's lower left; in a plot too low for it (a shock tube's
  // strip), one row: below the plot where the frame has room there (the strip's frame is
  // mostly empty below it, and a row inside covered a third of the tube), else along the plot's
  // bottom, so that it never covers the title.
  const int entry_width = pad + swatch + pad + widest + pad;
  const int column_height = pad + static_cast<int>(entries.size()) * row + pad / 2;
  const bool one_row = column_height > plot.height - 2 * pad;
  const int width = one_row ? static_cast<int>(entries.size()) * entry_width : entry_width;
  const int height = one_row ? pad + row + pad / 2 : column_height;
  const bool below = one_row && plot.y + plot.height + pad + height <= image.height();
  const int x = plot.x + (below ? 0 : pad);
  const int y = below ? plot.y + plot.height + pad : plot.y + plot.height - pad - height;
  for (int yy = std::max(y, plot.y); yy < y + height; ++yy) {
    for (int xx = x; xx < x + width; ++xx) image.blend(xx, yy, {0, 0, 0, 255}, 0.6f);
  }
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const int left = one_row ? x + static_cast<int>(k) * entry_width : x;
    const int top = one_row ? y + pad : y + pad + static_cast<int>(k) * row;
    const int baseline = top + font.ascender();
    image.fill({left + pad, baseline - swatch, swatch, swatch}, entries[k].colour);
    draw_text(image, font, entries[k].label, left + pad + swatch + pad, baseline, k_frame_text);
  }
}

}  // namespace blast::render
