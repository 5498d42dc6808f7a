// The line plot's legend (render/lineout/line_plot.hpp): in the corner the data leave empty, or
// beside or below the plot when no corner is empty, so that no point hides under it.
#include "render/lineout/line_plot.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <vector>

#include "render/text/font.hpp"

using namespace blast::render;

namespace {

PlotSeries dots(const std::string& label, Rgba colour, std::vector<double> x,
                std::vector<double> y) {
  PlotSeries s;
  s.label = label;
  s.style = SeriesStyle::dots;
  s.colour = colour;
  s.width = 6.0;
  s.x = std::move(x);
  s.y = std::move(y);
  return s;
}

struct Extent {
  int right = -1, bottom = -1;  ///< the largest column and row
};

/// How far right and down the pixels of colour c reach.
Extent extent_of(const Image& image, Rgba c) {
  Extent e;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (image.at(x, y) == c) e.right = std::max(e.right, x), e.bottom = std::max(e.bottom, y);
    }
  }
  return e;
}

/// The rightmost column and the lowest row the plot's frame runs along: dark ink down (across)
/// more than half the image.
Extent frame_of(const Image& image) {
  constexpr Rgba ink{25, 25, 25, 255};
  std::vector<int> column(static_cast<std::size_t>(image.width()), 0);
  std::vector<int> row(static_cast<std::size_t>(image.height()), 0);
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const int is_ink = image.at(x, y) == ink ? 1 : 0;
      column[static_cast<std::size_t>(x)] += is_ink;
      row[static_cast<std::size_t>(y)] += is_ink;
    }
  }
  Extent e;
  for (int x = 0; x < image.width(); ++x) {
    if (2 * column[static_cast<std::size_t>(x)] > image.height()) e.right = x;
  }
  for (int y = 0; y < image.height(); ++y) {
    if (2 * row[static_cast<std::size_t>(y)] > image.width()) e.bottom = y;
  }
  return e;
}

}  // namespace

TEST_CASE("a plot's legend takes an empty corner, else goes beside or below the plot", "[render]") {
  const Font font = embedded_font(12);
  PlotRequest r;
  r.width = 600;
  r.height = 400;
  r.x_min = 0.0;
  r.x_max = 1.0;
  const Rgba red{200, 30, 30, 255}, blue{30, 30, 200, 255};
  // The diagonal from the bottom left to the top right: the top left is the first empty corner.
  r.series = {dots("rising", red, {0.0, 0.25, 0.5, 0.75, 1.0}, {0.0, 0.25, 0.5, 0.75, 1.0})};
  LegendCorner placed = LegendCorner::best;
  const Image inside = draw_line_plot(r, font, &placed);
  CHECK(placed == LegendCorner::top_left);
  CHECK(extent_of(inside, red).right >= 0);
  CHECK(extent_of(inside, red).right <= frame_of(inside).right);

  // A point in every corner: the legend goes beside the plot, its red swatch right of the frame.
  r.series = {dots("ends", red, {0.0, 1.0, 0.0, 1.0}, {0.0, 0.0, 1.0, 1.0}),
              dots("mid", blue, {0.5}, {0.5})};
  const Image beside = draw_line_plot(r, font, &placed);
  CHECK(placed == LegendCorner::beside);
  CHECK(frame_of(beside).right > r.width / 2);
  CHECK(extent_of(beside, red).right > frame_of(beside).right);

  // With labels too long for a quarter of the width, below the plot instead.
  r.series[0].label = "corners of the data range, a label as long as a study's curve names";
  const Image below = draw_line_plot(r, font, &placed);
  CHECK(placed == LegendCorner::below);
  CHECK(frame_of(below).right > r.width * 3 / 4);
  CHECK(extent_of(below, red).bottom > frame_of(below).bottom);

  // Asked for a corner, it stays there even over data.
  r.legend = LegendCorner::top_right;
  (void)draw_line_plot(r, font, &placed);
  CHECK(placed == LegendCorner::top_right);
  r.legend = LegendCorner::beside;
  r.series = {dots("rising", red, {0.0, 1.0}, {0.0, 1.0})};
  (void)draw_line_plot(r, font, &placed);
  CHECK(placed == LegendCorner::beside);
}
