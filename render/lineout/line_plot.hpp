// A 2D line plot on the CPU for the lineouts: axes with nice ticks (linear, or decades on a log
// value axis), grid, axis labels, title, several series (lines, dots, vertical marks) and a
// legend. White background, dark ink: a plot for reports.
#pragma once

#include <string>
#include <vector>

#include "render/image.hpp"
#include "render/text/font.hpp"

namespace blast::render {

/// steps: each point's value held from half-way to the previous point to half-way to the next
/// (grid data: piecewise constant, not interpolated).
enum class SeriesStyle { line, steps, dots, vertical_marks };

struct PlotSeries {
  std::string label;
  SeriesStyle style = SeriesStyle::line;
  Rgba colour{0, 0, 0, 255};
  double width = 2.0;        ///< line width or dot diameter, pixels
  std::vector<double> x, y;  ///< vertical marks use x only
};

/// Where the legend goes: a corner inside the plot, or beside it on the right (the plot
/// narrower) or below it (the plot shorter). `best` takes the corner whose box covers the fewest
/// drawn points and line samples (ties in the order listed), or, if each covers some, `beside`
/// for a legend up to a quarter of the image wide and `below` for a wider one.
enum class LegendCorner { top_right, top_left, bottom_left, bottom_right, best, beside, below };

struct PlotRequest {
  int width = 800, height = 500;
  std::string title, x_label, y_label;
  bool log_y = false;
  bool log_x = false;  ///< logarithmic x axis (0 < x_min < x_max); points with x <= 0 are gaps
  double x_min = 0.0, x_max = 1.0;
  std::vector<PlotSeries> series;
  /// Where the legend goes; by default the corner the data leave empty, else outside the plot.
  LegendCorner legend = LegendCorner::best;
};

/// The plot; `font` for labels (a font of about height / 30 pixels reads well).
/// `placed` (if given) takes where the legend went (never `best`).
[[nodiscard]] Image draw_line_plot(const PlotRequest& request, const Font& font,
                                   LegendCorner* placed = nullptr);

}  // namespace blast::render
