// The GL part of a frame: one full-viewport triangle whose fragment shader looks up the grid
// cell under each pixel, maps its value through the colour table (linear or log10), tints SPH
// boundary / active cells, and composites the premultiplied particle layer on top; then the
// framebuffer (drawn upside down, so that its rows are top-down) is read into the Image.
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "render/colormap.hpp"
#include "render/colour_scale.hpp"
#include "render/gl/gl_context.hpp"
#include "render/gl/gl_objects.hpp"
#include "render/image.hpp"

namespace blast::render {

struct FieldPassInput {
  int image_width = 0, image_height = 0;
  PixelRect plot;  ///< the plot area in image pixels (top-down)

  const float* cells = nullptr;  ///< [ny][nx] field values; null: no grid (particles only)
  int nx = 0, ny = 0;
  /// Cell coordinates of a point p in plot pixels (from the plot's lower-left corner):
  /// cell = p * cell_scale + cell_offset; cell (i, j) covers [i, i + 1) x [j, j + 1).
  double cell_scale_x = 1.0, cell_scale_y = 1.0, cell_offset_x = 0.0, cell_offset_y = 0.0;
  const std::int8_t* regions = nullptr;  ///< [ny][nx] CellRegion; null: no overlay
  const Colormap* colormap = nullptr;
  ColourScaleMap scale;
  /// plot.width * plot.height premultiplied RGBA, rows bottom-up; null: no particles.
  const std::uint8_t* particles = nullptr;
  Rgba background{30, 30, 30, 255};  ///< outside the plot area
  Rgba outside{60, 60, 60, 255};     ///< inside the plot, outside the domain
  Rgba invalid{128, 128, 128, 255};  ///< NaN or infinite (<= 0 on a log scale: lowest colour)
};

class FieldPass {
 public:
  /// Draws in `context` (which must stay alive and current while drawing); each shader variant
  /// is compiled on its first use.
  explicit FieldPass(GlContext& context);
  ~FieldPass();
  FieldPass(const FieldPass&) = delete;
  FieldPass& operator=(const FieldPass&) = delete;

  /// Draws and reads back the whole image into `image` (reusing its storage when the size
  /// repeats). Throws std::runtime_error on a GL error.
  void draw(const FieldPassInput& input, Image& image);

 private:
  GlContext& context_;
  /// By variant: bit 0 log scale, bit 1 region overlay, bit 2 particles; compiled on first use.
  std::array<std::unique_ptr<GlProgram>, 8> programs_;
  GlVertexArray vertex_array_;
  GlFramebuffer framebuffer_;
  GlTexture cells_, regions_, colour_table_, particles_;
};

}  // namespace blast::render
