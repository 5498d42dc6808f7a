// See frame_layout.hpp.
#include "render/frame_layout.hpp"

#include <algorithm>
#include <cmath>

#include "render/text/text_painter.hpp"

namespace blast::render {

int frame_font_size(int width, int height) {
  return std::clamp(static_cast<int>(std::lround(std::min(width, height) / 48.0)), 10, 28);
}

FrameLayout frame_layout(const FrameLayoutRequest& r) {
  FrameLayout layout;
  const bool decorated = r.title || r.colour_bar;
  const int font_px = decorated ? r.font->pixel_size() : 0;
  const int margin = decorated ? std::max(4, font_px / 2) : 0;
  layout.margin = margin;

  int top = margin;
  if (r.title) {
    layout.title_baseline = margin + r.font->ascender();
    top = margin + r.font->line_height() + margin;
  }
  int right = 0;
  int bar_width = 0;
  if (r.colour_bar) {
    bar_width = std::max(10, font_px);
    int labels = 0;
    for (const auto& label : r.tick_labels) labels = std::max(labels, text_width(*r.font, label));
    // strip, tick marks, labels, the vertical field label, margins
    right = margin + bar_width + font_px / 3 + 3 + labels + margin + r.font->line_height() + margin;
  }
  const int available_width = std::max(1, r.width - right - 2 * margin);
  const int available_height = std::max(1, r.height - top - margin);
  const double scale =
      std::min(available_width / r.view.width(), available_height / r.view.height());
  const int plot_width =
      std::clamp(static_cast<int>(std::lround(r.view.width() * scale)), 1, available_width);
  const int plot_height =
      std::clamp(static_cast<int>(std::lround(r.view.height() * scale)), 1, available_height);
  // Centred across, right below the title: spare height goes to the bottom.
  layout.plot = {margin + (available_width - plot_width) / 2, top, plot_width, plot_height};
  if (r.colour_bar) {
    // As tall as the plot, but tall enough for its labels when the plot is a thin strip.
    const int readable = std::min(available_height, 10 * r.font->line_height());
    layout.colour_bar = {layout.plot.x + layout.plot.width + margin, layout.plot.y, bar_width,
                         std::max(layout.plot.height, readable)};
  }
  return layout;
}

}  // namespace blast::render
