// See lineout_writer.hpp.
#include "render/lineout/lineout_writer.hpp"

#include <cstdio>

#include "render/atomic_file.hpp"
#include "render/field_values.hpp"
#include "render/lineout/line_plot.hpp"
#include "render/ticks.hpp"
#include "scene/render_params.hpp"

namespace blast::render {
namespace {

void rows(std::string& out, const LineoutSeries& s) {
  char line[160];
  for (std::size_t k = 0; k < s.distance.size(); ++k) {
    std::snprintf(line, sizeof line, "%s,%.9g,%.9g,%.9g,%.9g\n", s.name.c_str(), s.distance[k],
                  s.x[k], s.y[k], s.value[k]);
    out += line;
  }
}

}  // namespace

std::string lineout_csv(const Lineout& lineout, const LineoutData& data) {
  std::string out = "series,distance,x,y," + std::string(render_field_name(lineout.field)) + "\n";
  rows(out, data.fvm);
  rows(out, data.sph);
  rows(out, data.reference);
  const double ux = (lineout.end[0] - lineout.start[0]) / data.length;
  const double uy = (lineout.end[1] - lineout.start[1]) / data.length;
  char line[160];
  for (double s : data.shock_crossings) {
    std::snprintf(line, sizeof line, "sedov_shock,%.9g,%.9g,%.9g,\n", s, lineout.start[0] + ux * s,
                  lineout.start[1] + uy * s);
    out += line;
  }
  return out;
}

Image lineout_plot(const Lineout& lineout, const LineoutData& data, const std::string& scene_name,
                   double time, long step, const Font& font) {
  PlotRequest request;
  request.width = lineout.width;
  request.height = lineout.height;
  request.title = scene_name + "   " + lineout.name + "   t = " + format_number(time) + "   step " +
                  std::to_string(step);
  request.x_label = "distance along the line from (" + format_number(lineout.start[0]) + ", " +
                    format_number(lineout.start[1]) + ")";
  request.y_label = field_label(lineout.field);
  request.log_y = lineout.log_axis;
  request.x_min = 0.0;
  request.x_max = data.length;
  if (!data.reference.empty()) {
    request.series.push_back({data.reference_label,
                              SeriesStyle::line,
                              {20, 20, 20, 255},
                              1.5,
                              data.reference.distance,
                              data.reference.value});
  }
  if (!data.fvm.empty()) {  // a stand-alone SPH run has no grid (its legend showed "FVM")
    request.series.push_back(
        {"FVM", SeriesStyle::steps, {31, 119, 180, 255}, 2.0, data.fvm.distance, data.fvm.value});
  }
  if (!data.sph.empty()) {
    request.series.push_back({"SPH particles",
                              SeriesStyle::dots,
                              {230, 110, 10, 255},
                              4.0,
                              data.sph.distance,
                              data.sph.value});
  }
  if (!data.shock_crossings.empty()) {
    request.series.push_back({data.reference_label,
                              SeriesStyle::vertical_marks,
                              {120, 120, 120, 255},
                              1.5,
                              data.shock_crossings,
                              {}});
  }
  return draw_line_plot(request, font);
}

void write_lineout_files(const std::filesystem::path& stem, const Lineout& lineout,
                         const LineoutData& data, const Image& plot, const PngOptions& png) {
  std::filesystem::path csv = stem;
  csv += ".csv";
  std::filesystem::path image = stem;
  image += ".png";
  write_file_atomically(csv, lineout_csv(lineout, data));
  write_png(image, plot, png);
}

}  // namespace blast::render
