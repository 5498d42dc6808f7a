// See plot_canvas.hpp. Coverage of a pixel by a stroke of half-width w at distance d from its
// centre: clamp(w + 0.5 - d, 0, 1), a box-filter approximation that is exact for axis-aligned
// edges and good enough for a plot.
#include "render/lineout/plot_canvas.hpp"

#include <algorithm>
#include <cmath>

namespace blast::render {
namespace {

double distance_to_segment(Point p, Point a, Point b) {
  const double vx = b.x - a.x, vy = b.y - a.y;
  const double length2 = vx * vx + vy * vy;
  double t = length2 > 0.0 ? ((p.x - a.x) * vx + (p.y - a.y) * vy) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * vx), p.y - (a.y + t * vy));
}

}  // namespace

void draw_line(Image& image, Point a, Point b, double width, Rgba colour, const PixelRect& clip) {
  const double half = 0.5 * width;
  const int x0 = std::max(clip.x, static_cast<int>(std::floor(std::min(a.x, b.x) - half - 1)));
  const int x1 =
      std::min(clip.x + clip.width - 1, static_cast<int>(std::ceil(std::max(a.x, b.x) + half + 1)));
  const int y0 = std::max(clip.y, static_cast<int>(std::floor(std::min(a.y, b.y) - half - 1)));
  const int y1 = std::min(clip.y + clip.height - 1,
                          static_cast<int>(std::ceil(std::max(a.y, b.y) + half + 1)));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const double d = distance_to_segment({x + 0.5, y + 0.5}, a, b);
      const double cover = std::clamp(half + 0.5 - d, 0.0, 1.0);
      if (cover > 0.0) image.blend(x, y, colour, static_cast<float>(cover));
    }
  }
}

void draw_polyline(Image& image, const std::vector<Point>& points, double width, Rgba colour,
                   const PixelRect& clip, double dash, double gap) {
  if (points.size() < 2) return;
  if (!(dash > 0.0)) {
    // A solid polyline: pixels shared by consecutive segments would be blended twice, so draw
    // into a coverage mask (maximum over segments) first.
    const int w = clip.width, h = clip.height;
    std::vector<float> mask(static_cast<std::size_t>(w) * h, 0.0f);
    const double half = 0.5 * width;
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
      const Point a = points[k], b = points[k + 1];
      const int x0 =
          std::max(0, static_cast<int>(std::floor(std::min(a.x, b.x) - half - 1)) - clip.x);
      const int x1 =
          std::min(w - 1, static_cast<int>(std::ceil(std::max(a.x, b.x) + half + 1)) - clip.x);
      const int y0 =
          std::max(0, static_cast<int>(std::floor(std::min(a.y, b.y) - half - 1)) - clip.y);
      const int y1 =
          std::min(h - 1, static_cast<int>(std::ceil(std::max(a.y, b.y) + half + 1)) - clip.y);
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          const double d = distance_to_segment({clip.x + x + 0.5, clip.y + y + 0.5}, a, b);
          float& m = mask[static_cast<std::size_t>(y) * w + x];
          m = std::max(m, static_cast<float>(std::clamp(half + 0.5 - d, 0.0, 1.0)));
        }
      }
    }
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const float m = mask[static_cast<std::size_t>(y) * w + x];
        if (m > 0.0f) image.blend(clip.x + x, clip.y + y, colour, m);
      }
    }
    return;
  }
  // Dashes: walk along the polyline, switching on and off every dash / gap pixels.
  bool on = true;
  double left = dash;  // pixels left in the current dash or gap
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    Point a = points[k];
    const Point b = points[k + 1];
    double length = std::hypot(b.x - a.x, b.y - a.y);
    while (length > 0.0) {
      const double step = std::min(left, length);
      const double f = step / length;
      const Point m{a.x + (b.x - a.x) * f, a.y + (b.y - a.y) * f};
      if (on) draw_line(image, a, m, width, colour, clip);
      a = m;
      length -= step;
      left -= step;
      if (left <= 1e-9) {
        on = !on;
        left = on ? dash : gap;
      }
    }
  }
}

void draw_disc(Image& image, Point c, double radius, Rgba colour, const PixelRect& clip) {
  const int x0 = std::max(clip.x, static_cast<int>(std::floor(c.x - radius - 1)));
  const int x1 = std::min(clip.x + clip.width - 1, static_cast<int>(std::ceil(c.x + radius + 1)));
  const int y0 = std::max(clip.y, static_cast<int>(std::floor(c.y - radius - 1)));
  const int y1 = std::min(clip.y + clip.height - 1, static_cast<int>(std::ceil(c.y + radius + 1)));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const double d = std::hypot(x + 0.5 - c.x, y + 0.5 - c.y);
      const double cover = std::clamp(radius + 0.5 - d, 0.0, 1.0);
      if (cover > 0.0) image.blend(x, y, colour, static_cast<float>(cover));
    }
  }
}

}  // namespace blast::render
