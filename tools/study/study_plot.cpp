// See study_plot.hpp.
#include "study/study_plot.hpp"

#include <algorithm>
#include <cmath>

#include "render/lineout/line_plot.hpp"
#include "render/png_io.hpp"
#include "render/text/font.hpp"
#include "study/study_analysis.hpp"
#include "study/study_report.hpp"

namespace blast::tools {
// One colour per method, so that a method keeps its colour across studies; further curves of the
// same method (other axis values) take the next colours of the palette.
render::Rgba method_colour(Method m) {
  switch (m) {
    case Method::fvm:
      return {31, 119, 180, 255};
    case Method::sph:
      return {255, 127, 14, 255};
    case Method::hybrid:
      return {44, 160, 44, 255};
  }
  return {0, 0, 0, 255};
}

namespace {

const render::Rgba k_palette[] = {{214, 39, 40, 255},  {148, 103, 189, 255}, {140, 86, 75, 255},
                                  {227, 119, 194, 255}, {127, 127, 127, 255}, {188, 189, 34, 255},
                                  {23, 190, 207, 255}};

}  // namespace

void write_study_plot(const std::filesystem::path& path, const Study& study,
                      const StudyResults& results) {
  render::PlotRequest request;
  request.width = 900;
  request.height = 600;
  request.log_x = request.log_y = true;
  request.legend = render::LegendCorner::best;
  request.title = "study " + study.name + ": " + std::string(study_error_name(study.error)) +
                  " against " + (study.plot_cpu_time ? "CPU" : "wall") + " time";
  request.x_label = std::string(study.plot_cpu_time ? "CPU" : "wall") +
                    " time of set-up + run [s]";
  request.y_label = std::string(study_error_name(study.error));

  std::vector<double> cost, error;
  for (const auto& r : results.points) {
    cost.push_back(r.plotted_cost(study));
    error.push_back(r.error(study.error));
  }
  double low = INFINITY, high = 0.0;
  for (std::size_t k = 0; k < cost.size(); ++k) {
    if (!std::isfinite(error[k]) || !(cost[k] > 0.0)) continue;
    low = std::min(low, cost[k]);
    high = std::max(high, cost[k]);
  }
  if (!(low <= high)) low = 0.1, high = 10.0;
  request.x_min = low / 1.6;
  request.x_max = high * 1.6;

  // The front first, so that the curves are drawn over it.
  const std::vector<std::size_t> front = pareto_front(cost, error);
  render::PlotSeries front_line{"Pareto front", render::SeriesStyle::line,
                                {200, 200, 200, 255}, 9.0, {}, {}};
  render::PlotSeries front_rings{"", render::SeriesStyle::dots, {20, 20, 20, 255}, 14.0, {}, {}};
  for (std::size_t k : front) {
    front_line.x.push_back(cost[k]);
    front_line.y.push_back(error[k]);
    front_rings.x.push_back(cost[k]);
    front_rings.y.push_back(error[k]);
  }
  request.series.push_back(front_line);
  request.series.push_back(front_rings);

  std::size_t extra = 0;
  std::vector<Method> coloured;
  for (const StudyCurve& c : study_curves(results)) {
    const Method m = results.points[c.members.front()].point.method;
    render::Rgba colour = method_colour(m);
    if (std::find(coloured.begin(), coloured.end(), m) != coloured.end()) {
      colour = k_palette[extra++ % std::size(k_palette)];
    }
    coloured.push_back(m);
    bool any = false;
    render::PlotSeries line{c.label, render::SeriesStyle::line, colour, 2.0, {}, {}};
    render::PlotSeries dots{"", render::SeriesStyle::dots, colour, 8.0, {}, {}};
    // By wall time, so that the line does not double back when a finer point was cheaper.
    std::vector<std::size_t> members = c.members;
    std::sort(members.begin(), members.end(),
              [&](std::size_t a, std::size_t b) { return cost[a] < cost[b]; });
    for (std::size_t k : members) {
      if (!std::isfinite(error[k])) continue;
      any = true;
      line.x.push_back(cost[k]);
      line.y.push_back(error[k]);
      dots.x.push_back(cost[k]);
      dots.y.push_back(error[k]);
    }
    if (!any) line.label += " (no completed point)";
    request.series.push_back(line);
    request.series.push_back(dots);
  }
  const render::Font font = render::open_font(17);
  const render::Image image = render::draw_line_plot(request, font);
  render::PngOptions options;
  options.text = {{"study", study.name}, {"study_file", study.source_path},
                  {"error", std::string(study_error_name(study.error))}};
  render::write_png(path, image, options);
}

}  // namespace blast::tools
