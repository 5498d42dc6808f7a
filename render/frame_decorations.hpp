// What a frame shows around and over the field: the title (scene, field, time, step), the
// colour bar with its ticks, tick labels and field label, and the legend of the SPH region
// colours. All drawn on the CPU after the GL read-back.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "render/colormap.hpp"
#include "render/colour_scale.hpp"
#include "render/frame_layout.hpp"
#include "render/ticks.hpp"

namespace blast::render {

inline constexpr Rgba k_frame_background{30, 30, 30, 255};
inline constexpr Rgba k_frame_text{235, 235, 235, 255};

/// Ticks of the colour bar: linear, or decades on a log scale.
[[nodiscard]] std::vector<Tick> colour_bar_ticks(const ColourScaleMap& scale);

void draw_title(Image& image, const FrameLayout& layout, const Font& font, std::string_view text);

/// The strip (high values at the top), a frame around it, ticks with labels on its right and
/// the field label reading upwards beside them.
void draw_colour_bar(Image& image, const FrameLayout& layout, const Font& font,
                     const Colormap& colormap, const ColourScaleMap& scale,
                     const std::vector<Tick>& ticks, std::string_view label);

struct LegendEntry {
  std::string label;
  Rgba colour;
};

/// A box of colour swatches with labels in the lower-left corner of the plot; for a plot too low
/// for that column (a shock tube's strip), one row of them below the plot if the image has room
/// there, else along the plot's bottom.
void draw_legend(Image& image, const PixelRect& plot, const Font& font,
                 const std::vector<LegendEntry>& entries);

}  // namespace blast::render
