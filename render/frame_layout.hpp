// Where things go in a frame of width x height pixels: a title band at the top, a colour bar
// with its tick labels and field label on the right, and the plot area in between, sized to the
// view window's aspect ratio (square cells stay square), centred across and right below the
// title. Without title and colour
// bar the plot fills the whole image (up to the aspect ratio).
#pragma once

#include <string>
#include <vector>

#include "render/image.hpp"
#include "render/text/font.hpp"
#include "render/view_window.hpp"

namespace blast::render {

struct FrameLayout {
  PixelRect plot;          ///< the field, top-down image pixels
  PixelRect colour_bar;    ///< the colour strip; width 0 without a colour bar
  int title_baseline = 0;  ///< row of the title's baseline; 0 without a title
  int margin = 0;
};

struct FrameLayoutRequest {
  int width = 0, height = 0;
  ViewWindow view;
  bool title = true;
  bool colour_bar = true;
  const Font* font = nullptr;            ///< required with a title or colour bar
  std::vector<std::string> tick_labels;  ///< widest one sets the colour bar's label column
};

[[nodiscard]] FrameLayout frame_layout(const FrameLayoutRequest& request);

/// The font size used for a frame of this size.
[[nodiscard]] int frame_font_size(int width, int height);

}  // namespace blast::render
