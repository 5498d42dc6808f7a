// Anti-aliased 2D drawing on an Image for the lineout plots: lines of any width (coverage from
// the distance to the segment), dashed polylines, filled discs. On the CPU: a plot has a few
// thousand segments, and llvmpipe's core profile has no wide lines anyway.
#pragma once

#include <vector>

#include "render/image.hpp"

namespace blast::render {

struct Point {
  double x = 0.0, y = 0.0;  ///< image pixels, y down; pixel (i, j) has its centre at (i+.5, j+.5)
};

/// A segment `width` pixels wide with round ends, limited to `clip`.
void draw_line(Image& image, Point a, Point b, double width, Rgba colour, const PixelRect& clip);

/// A polyline; with dash > 0, drawn `dash` pixels on and `gap` off along its length.
void draw_polyline(Image& image, const std::vector<Point>& points, double width, Rgba colour,
                   const PixelRect& clip, double dash = 0.0, double gap = 0.0);

/// A filled disc of `radius` pixels.
void draw_disc(Image& image, Point centre, double radius, Rgba colour, const PixelRect& clip);

}  // namespace blast::render
