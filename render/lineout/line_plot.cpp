// See line_plot.hpp. Steps: 1. value range of every series (positive values on a log axis),
// padded; 2. ticks and the margins their labels need; 3. grid, series, frame, ticks, labels,
// legend.
#include "render/lineout/line_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/lineout/plot_canvas.hpp"
#include "render/text/text_painter.hpp"
#include "render/ticks.hpp"

namespace blast::render {
namespace {

constexpr Rgba k_ink{25, 25, 25, 255};
constexpr Rgba k_grid{225, 225, 225, 255};
constexpr Rgba k_paper{255, 255, 255, 255};

struct Range {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
};

Range value_range(const PlotRequest& r) {
  Range range;
  for (const auto& s : r.series) {
    if (s.style == SeriesStyle::vertical_marks) continue;
    for (double v : s.y) {
      if (!std::isfinite(v) || (r.log_y && !(v > 0.0))) continue;
      range.low = std::min(range.low, v);
      range.high = std::max(range.high, v);
    }
  }
  if (!(range.low <= range.high)) return r.log_y ? Range{0.1, 10.0} : Range{0.0, 1.0};
  if (r.log_y) {
    if (!(range.high > range.low)) range.low *= 0.5, range.high *= 2.0;
    const double pad = std::pow(range.high / range.low, 0.05);
    return {range.low / pad, range.high * pad};
  }
  if (!(range.high > range.low)) {
    const double half = range.low != 0.0 ? 0.1 * std::abs(range.low) : 1.0;
    return {range.low - half, range.high + half};
  }
  const double pad = 0.05 * (range.high - range.low);
  return {range.low - pad, range.high + pad};
}

/// The space around the plot's texts and boxes, pixels.
int plot_pad(const Font& font) { return std::max(4, font.pixel_size() / 2); }

/// The legend's entries (the labelled series) and its box: a line sample and a label per row.
struct LegendLayout {
  std::vector<const PlotSeries*> shown;
  int sample = 0, row = 0, width = 0, height = 0;
};

LegendLayout legend_layout(const PlotRequest& r, const Font& font) {
  const int pad = plot_pad(font);
  LegendLayout l;
  l.sample = 2 * font.pixel_size();
  l.row = font.line_height() + 2;
  int widest = 0;
  for (const auto& s : r.series) {
    if (s.label.empty()) continue;
    l.shown.push_back(&s);
    widest = std::max(widest, text_width(font, s.label));
  }
  l.width = pad + l.sample + pad + widest + pad;
  l.height = pad + static_cast<int>(l.shown.size()) * l.row;
  return l;
}

/// The plot with its legend at `outside` (LegendCorner::beside or below), or, for any other
/// value, inside the plot in r.legend's corner (the emptiest for `best`); `corner_inside` (if
/// given) takes the corner chosen inside and `legend_covers_ink` whether the legend's box there
/// covers any drawn point or line sample.
Image render_plot(const PlotRequest& r, const Font& font, LegendCorner outside,
                  LegendCorner* corner_inside, bool* legend_covers_ink) {
  Image image(r.width, r.height, k_paper);
  // 1.
  const Range y_range = value_range(r);
  auto y_position = [&](double v) {
    return r.log_y ? (std::log10(v) - std::log10(y_range.low)) /
                         (std::log10(y_range.high) - std::log10(y_range.low))
                   : (v - y_range.low) / (y_range.high - y_range.low);
  };
  // 2.
  const std::vector<Tick> x_ticks =
      r.log_x ? log_ticks(r.x_min, r.x_max, 7) : linear_ticks(r.x_min, r.x_max, 7);
  const std::vector<Tick> y_ticks = r.log_y ? log_ticks(y_range.low, y_range.high, 6)
                                            : linear_ticks(y_range.low, y_range.high, 6);
  int y_label_width = 0;
  for (const Tick& t : y_ticks) y_label_width = std::max(y_label_width, text_width(font, t.label));
  const int pad = plot_pad(font);
  const int tick = std::max(4, font.pixel_size() / 3);
  const LegendLayout legend = legend_layout(r, font);
  const std::vector<const PlotSeries*>& shown = legend.shown;
  const int sample = legend.sample, row = legend.row;
  const int legend_width = legend.width, legend_height = legend.height;
  const bool beside = outside == LegendCorner::beside && !shown.empty();
  const bool below = outside == LegendCorner::below && !shown.empty();
  const int left = pad + font.line_height() + pad + y_label_width + tick + 3;
  const int right = pad + text_width(font, x_ticks.empty() ? "" : x_ticks.back().label) / 2 + pad +
                    (beside ? legend_width + pad : 0);
  const int top = pad + font.line_height() + pad;
  const int bottom = tick + 3 + font.line_height() + pad + font.line_height() + pad +
                     (below ? legend_height + pad : 0);
  const PixelRect plot{left, top, std::max(1, r.width - left - right),
                       std::max(1, r.height - top - bottom)};
  auto px = [&](double x) {
    const double f = r.log_x ? std::log(x / r.x_min) / std::log(r.x_max / r.x_min)
                             : (x - r.x_min) / (r.x_max - r.x_min);
    return plot.x + f * plot.width;
  };
  auto py = [&](double v) { return plot.y + (1.0 - y_position(v)) * plot.height; };

  // 3. Grid.
  for (const Tick& t : x_ticks) {
    image.fill({static_cast<int>(std::floor(px(t.value))), plot.y, 1, plot.height}, k_grid);
  }
  for (const Tick& t : y_ticks) {
    image.fill({plot.x, static_cast<int>(std::floor(py(t.value))), plot.width, 1}, k_grid);
  }
  // Series, in order (later ones on top). `drawn` keeps where ink went (points, and samples
  // along the lines) for the legend's placement.
  std::vector<Point> drawn;
  auto sample_line = [&](const std::vector<Point>& line) {
    for (std::size_t k = 0; k < line.size(); ++k) {
      drawn.push_back(line[k]);
      if (k == 0) continue;
      for (int t = 1; t < 16; ++t) {
        const double f = t / 16.0;
        drawn.push_back({line[k - 1].x + f * (line[k].x - line[k - 1].x),
                         line[k - 1].y + f * (line[k].y - line[k - 1].y)});
      }
    }
  };
  for (const auto& s : r.series) {
    if (s.style == SeriesStyle::vertical_marks) {
      for (double x : s.x) {
        draw_polyline(image, {{px(x), double(plot.y)}, {px(x), double(plot.y + plot.height)}},
                      s.width, s.colour, plot, 7.0, 5.0);
      }
      continue;
    }
    std::vector<Point> points;
    auto flush = [&] {
      if (s.style != SeriesStyle::dots) draw_polyline(image, points, s.width, s.colour, plot);
      sample_line(points);
      points.clear();
    };
    for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      const double v = s.y[k];
      if (!std::isfinite(v) || (r.log_y && !(v > 0.0)) || (r.log_x && !(s.x[k] > 0.0))) {
        flush();  // a gap in the line
        continue;
      }
      const Point p{px(s.x[k]), py(v)};
      if (s.style == SeriesStyle::dots) {
        draw_disc(image, p, 0.5 * s.width, s.colour, plot);
        drawn.push_back(p);
      } else if (s.style == SeriesStyle::steps) {
        const double before = k > 0 ? px(0.5 * (s.x[k - 1] + s.x[k])) : p.x;
        const double after = k + 1 < s.x.size() ? px(0.5 * (s.x[k] + s.x[k + 1])) : p.x;
        points.push_back({before, p.y});
        points.push_back({after, p.y});
      } else {
        points.push_back(p);
      }
    }
    flush();
  }
  // Frame, ticks and labels.
  image.fill({plot.x - 1, plot.y - 1, plot.width + 2, 1}, k_ink);
  image.fill({plot.x - 1, plot.y + plot.height, plot.width + 2, 1}, k_ink);
  image.fill({plot.x - 1, plot.y, 1, plot.height}, k_ink);
  image.fill({plot.x + plot.width, plot.y, 1, plot.height}, k_ink);
  const int x_label_baseline = plot.y + plot.height + tick + 3 + font.ascender();
  for (const Tick& t : x_ticks) {
    const int x = static_cast<int>(std::floor(px(t.value)));
    image.fill({x, plot.y + plot.height, 1, tick}, k_ink);
    draw_text(image, font, t.label, x, x_label_baseline, k_ink, Align::centre);
  }
  for (const Tick& t : y_ticks) {
    const int y = static_cast<int>(std::floor(py(t.value)));
    image.fill({plot.x - tick, y, tick, 1}, k_ink);
    draw_text(image, font, t.label, plot.x - tick - 3,
              y + static_cast<int>(std::lround(0.36 * font.ascender())), k_ink, Align::right);
  }
  draw_text(image, font, fit_text(font, r.x_label, plot.width), plot.x + plot.width / 2,
            x_label_baseline + font.descender() + pad + font.ascender(), k_ink, Align::centre);
  draw_text_vertical(image, font, r.y_label, pad + font.ascender(), plot.y + plot.height / 2,
                     k_ink);
  draw_text(image, font, fit_text(font, r.title, r.width - plot.x - pad), plot.x,
            pad + font.ascender(), k_ink);

  // Legend, in a corner inside the plot, or beside or below it.
  if (!shown.empty()) {
    const int width = legend_width, height = legend_height;
    auto corner_box = [&](LegendCorner corner) {
      const bool right_side =
          corner == LegendCorner::top_right || corner == LegendCorner::bottom_right;
      const bool top_side = corner == LegendCorner::top_right || corner == LegendCorner::top_left;
      return PixelRect{right_side ? plot.x + plot.width - width - pad : plot.x + pad,
                       top_side ? plot.y + pad : plot.y + plot.height - height - pad, width,
                       height};
    };
    auto ink_under = [&](const PixelRect& b) {
      return static_cast<std::size_t>(
          std::count_if(drawn.begin(), drawn.end(), [&](const Point& q) {
            return q.x >= b.x - pad && q.x <= b.x + b.width + pad && q.y >= b.y - pad &&
                   q.y <= b.y + b.height + pad;
          }));
    };
    LegendCorner corner = r.legend;
    std::size_t fewest = drawn.size() + 1;
    if (corner == LegendCorner::best) {
      for (LegendCorner c : {LegendCorner::top_right, LegendCorner::top_left,
                             LegendCorner::bottom_left, LegendCorner::bottom_right}) {
        const std::size_t covered = ink_under(corner_box(c));
        if (covered < fewest) fewest = covered, corner = c;
      }
    } else if (corner != LegendCorner::beside && corner != LegendCorner::below) {
      fewest = ink_under(corner_box(corner));
    }
    if (corner_inside) *corner_inside = corner;
    if (legend_covers_ink) *legend_covers_ink = fewest > 0;
    const PixelRect box = beside  ? PixelRect{r.width - width - pad, plot.y, width, height}
                          : below ? PixelRect{plot.x, r.height - height - pad, width, height}
                                  : corner_box(corner);
    image.fill(box, k_paper);
    image.fill({box.x, box.y, box.width, 1}, k_grid);
    image.fill({box.x, box.y + box.height, box.width, 1}, k_grid);
    image.fill({box.x, box.y, 1, box.height}, k_grid);
    image.fill({box.x + box.width, box.y, 1, box.height + 1}, k_grid);
    for (std::size_t k = 0; k < shown.size(); ++k) {
      const PlotSeries& s = *shown[k];
      const int baseline = box.y + pad / 2 + static_cast<int>(k) * row + font.ascender();
      const double mid = baseline - 0.35 * font.ascender();
      const double x0 = box.x + pad, x1 = box.x + pad + sample;
      if (s.style == SeriesStyle::dots) {
        draw_disc(image, {0.5 * (x0 + x1), mid}, 0.5 * s.width + 0.5, s.colour, box);
      } else {
        draw_polyline(image, {{x0, mid}, {x1, mid}}, s.width, s.colour, box,
                      s.style == SeriesStyle::vertical_marks ? 7.0 : 0.0, 5.0);
      }
      draw_text(image, font, s.label, box.x + pad + sample + pad, baseline, k_ink);
    }
  }
  return image;
}

}  // namespace

// With LegendCorner::best and every corner over some of the data (a marker hidden under the
// legend in a study's error-against-time plot), the plot is drawn again with the legend beside
// it (narrower) or, if the legend is wider than a quarter of the image (long labels, which
// left a plot of half the width), below it (shorter).
Image draw_line_plot(const PlotRequest& r, const Font& font, LegendCorner* placed) {
  LegendCorner where = r.legend;
  if (where != LegendCorner::beside && where != LegendCorner::below) {
    bool covers = false;
    Image inside = render_plot(r, font, LegendCorner::best, &where, &covers);
    if (!covers || r.legend != LegendCorner::best) {
      if (placed) *placed = where;
      return inside;
    }
    where = 4 * legend_layout(r, font).width <= r.width ? LegendCorner::beside : LegendCorner::below;
  }
  if (placed) *placed = where;
  return render_plot(r, font, where, nullptr, nullptr);
}

}  // namespace blast::render
