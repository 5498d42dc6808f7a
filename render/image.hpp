// An 8-bit RGBA raster with top-down rows (as PNG stores them), and the few drawing operations
// the frame decorations and the lineout plots need: filled rectangles and alpha blending.
// The GL colour buffer is bottom-up; gl/field_pass draws upside down so that it reads back
// top-down rows.
#pragma once

#include <cstdint>
#include <vector>

namespace blast::render {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba&, const Rgba&) = default;
};

/// An axis-aligned rectangle of pixels: columns [x, x + width), rows [y, y + height), y down.
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
  [[nodiscard]] bool contains(int px, int py) const {
    return px >= x && px < x + width && py >= y && py < y + height;
  }
  friend bool operator==(const PixelRect&, const PixelRect&) = default;
};

class Image {
 public:
  Image() = default;
  Image(int width, int height, Rgba fill = {0, 0, 0, 255});

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  /// Row-major RGBA bytes, row 0 at the top.
  [[nodiscard]] const std::uint8_t* data() const { return pixels_.data(); }
  [[nodiscard]] std::uint8_t* data() { return pixels_.data(); }
  [[nodiscard]] std::size_t byte_size() const { return pixels_.size(); }

  [[nodiscard]] Rgba at(int x, int y) const;
  void set(int x, int y, Rgba colour);
  /// Source-over blend of `colour` with coverage `alpha` in [0, 1]; outside pixels are ignored.
  void blend(int x, int y, Rgba colour, float alpha);
  /// Fills the part of `rect` inside the image.
  void fill(const PixelRect& rect, Rgba colour);

  friend bool operator==(const Image&, const Image&) = default;

 private:
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> pixels_;
};

}  // namespace blast::render
