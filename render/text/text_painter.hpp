// Drawing text on an Image with a Font: measured, aligned, horizontal or rotated a quarter turn
// (for a vertical axis label). Coverage is blended with the text colour; no kerning.
#pragma once

#include <string>
#include <string_view>

#include "render/image.hpp"
#include "render/text/font.hpp"

namespace blast::render {

enum class Align { left, centre, right };

/// Sum of the advances of `text`.
[[nodiscard]] int text_width(const Font& font, std::string_view text);

/// `text`, or its beginning followed by "..." when it is wider than `max_width` pixels.
[[nodiscard]] std::string fit_text(const Font& font, std::string_view text, int max_width);

/// Draws `text` with its baseline at row `baseline`; `x` is the left end, the centre or the
/// right end of the text as `align` says.
void draw_text(Image& image, const Font& font, std::string_view text, int x, int baseline,
               Rgba colour, Align align = Align::left);

/// Draws `text` reading bottom to top (rotated 90 degrees anticlockwise) with its baseline at
/// column `baseline`; `y` is the text's centre row.
void draw_text_vertical(Image& image, const Font& font, std::string_view text, int baseline,
                        int y_centre, Rgba colour);

}  // namespace blast::render
