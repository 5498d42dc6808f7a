// See compare_plots.hpp.
#include "compare/compare_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "compare/compare_reference.hpp"
#include "render/lineout/line_plot.hpp"
#include "render/png_io.hpp"
#include "render/text/font.hpp"
#include "study/study_plot.hpp"

namespace blast::tools {
namespace {

constexpr render::Rgba k_reference_colour{0, 0, 0, 255};
constexpr render::Rgba k_sedov_colour{150, 150, 150, 255};
constexpr render::Rgba k_particles_colour{20, 90, 20, 255};  // the hybrid's particles

render::PlotRequest time_plot(const Compare& compare, std::string title, std::string y_label) {
  render::PlotRequest r;
  r.width = 900;
  r.height = 560;
  r.title = std::move(title);
  r.x_label = "simulated time [us]";
  r.y_label = std::move(y_label);
  r.x_min = 0.0;
  r.x_max = compare.end_time * 1e6;
  return r;
}

render::PlotSeries line_of(const std::string& label, render::Rgba colour, const TimeSeries& s,
                           double width = 2.5) {
  render::PlotSeries out{label, render::SeriesStyle::line, colour, width, {}, {}};
  for (std::size_t k = 0; k < s.time.size(); ++k) {
    out.x.push_back(s.time[k] * 1e6);
    out.y.push_back(s.value[k]);
  }
  return out;
}

void write(const std::filesystem::path& path, const render::PlotRequest& request,
           const Compare& compare, const std::string& figure) {
  const render::Font font = render::open_font(17);
  render::PngOptions options;
  options.text = {{"compare", compare.name}, {"compare_file", compare.source_path},
                  {"figure", figure}};
  render::write_png(path, render::draw_line_plot(request, font), options);
}

std::string method_label(Method m) {
  switch (m) {
    case Method::fvm:
      return "FVM";
    case Method::sph:
      return "SPH";
    case Method::hybrid:
      return "hybrid";
  }
  return "?";
}

}  // namespace

void write_runtime_plot(const std::filesystem::path& path, const Compare& compare,
                        const CompareData& data) {
  render::PlotRequest r = time_plot(compare, "compare " + compare.name + ": wall time of each method",
                                    "wall time [s]");
  for (const MethodData& m : data.methods) {
    r.series.push_back(line_of(method_label(m.run->method), method_colour(m.run->method), m.wall));
  }
  write(path, r, compare, "runtime");
}

void write_speedup_plot(const std::filesystem::path& path, const Compare& compare,
                        const CompareData& data) {
  render::PlotRequest r =
      time_plot(compare, "compare " + compare.name + ": speed-up at equal simulated time",
                "wall-time ratio");
  const std::vector<double> times =
      sample_times(compare.end_time, compare.curve_samples, compare.times);
  const MethodData *fvm = nullptr, *sph = nullptr, *hybrid = nullptr;
  for (const MethodData& m : data.methods) {
    if (m.run->method == Method::fvm) fvm = &m;
    if (m.run->method == Method::sph) sph = &m;
    if (m.run->method == Method::hybrid) hybrid = &m;
  }
  auto add = [&](const MethodData* slow, const MethodData* fast, const std::string& label,
                 render::Rgba colour) {
    if (!slow || !fast) return;
    TimeSeries s;
    for (double t : times) {
      const double v = speed_up(slow->wall, fast->wall, t);
      if (!std::isfinite(v)) continue;
      s.time.push_back(t);
      s.value.push_back(v);
    }
    r.series.push_back(line_of(label, colour, s));
  };
  add(sph, hybrid, "hybrid over SPH", method_colour(Method::hybrid));
  add(sph, fvm, "FVM over SPH", method_colour(Method::fvm));
  add(fvm, hybrid, "hybrid over FVM", {148, 103, 189, 255});
  write(path, r, compare, "speedup");
}

void write_curve_plot(const std::filesystem::path& path, const Compare& compare,
                      const CompareData& data, bool peak) {
  render::PlotRequest r = time_plot(
      compare, "compare " + compare.name + (peak ? ": peak density" : ": shock radius"),
      peak ? "peak density [kg/m^3]" : "shock radius [m]");
  r.log_y = peak;
  if (!data.sedov_shock.empty()) {
    TimeSeries sedov = data.sedov_shock;
    if (peak) {
      const Scene& s = reference_scene(compare);
      for (double& v : sedov.value) v = (s.gamma + 1.0) / (s.gamma - 1.0) * s.ambient.density;
    }
    r.series.push_back(line_of(peak ? "Sedov-Taylor strong shock" : "Sedov-Taylor", k_sedov_colour,
                               sedov, 2.0));
  }
  if (!data.reference_shock.empty()) {
    r.series.push_back(line_of("radial reference", k_reference_colour,
                               peak ? data.reference_peak : data.reference_shock, 2.0));
  }
  for (const MethodData& m : data.methods) {
    // Once the shock has left a method's domain there is no shock to plot: those times are a
    // gap in both curves, not a fall to zero.
    TimeSeries curve = peak ? m.peak_density : m.shock_radius;
    for (std::size_t k = 0; k < curve.value.size() && k < m.shock_radius.value.size(); ++k) {
      if (shock_left_domain(m.shock_radius.time[k], m.shock_radius.value[k])) curve.value[k] = NAN;
    }
    r.series.push_back(line_of(method_label(m.run->method), method_colour(m.run->method), curve));
  }
  write(path, r, compare, peak ? "peak_density" : "shock_radius");
}

void write_lineout_plot(const std::filesystem::path& path, const Compare& compare,
                        const LineoutAt& at) {
  render::PlotRequest r;
  r.width = 900;
  r.height = 560;
  char title[160];
  std::snprintf(title, sizeof title, "compare %s: density along +x at t = %.4g us",
                compare.name.c_str(), at.time * 1e6);
  r.title = title;
  r.x_label = "distance from the charge centre [m]";
  r.y_label = "density [kg/m^3]";
  r.x_min = 0.0;
  r.x_max = at.length;
  // Reference lines under the methods, particles over the cells.
  auto order = [](const LineoutCurve& c) {
    return c.series == "sedov-taylor" ? 0 : c.series == k_reference_name ? 1 : c.particles ? 3 : 2;
  };
  std::vector<const LineoutCurve*> curves;
  for (const LineoutCurve& c : at.curves) curves.push_back(&c);
  std::stable_sort(curves.begin(), curves.end(),
                   [&](const LineoutCurve* a, const LineoutCurve* b) { return order(*a) < order(*b); });
  for (const LineoutCurve* c : curves) {
    render::PlotSeries s;
    s.x = c->radius;
    s.y = c->density;
    if (c->series == "sedov-taylor") {
      s = {"Sedov-Taylor", render::SeriesStyle::line, k_sedov_colour, 2.0, c->radius, c->density};
    } else if (c->series == k_reference_name) {
      s = {"radial reference", render::SeriesStyle::line, k_reference_colour, 2.0, c->radius,
           c->density};
    } else {
      Method m = Method::fvm;
      for (Method k : {Method::fvm, Method::sph, Method::hybrid}) {
        if (c->series.starts_with(method_name(k))) m = k;
      }
      s.label = method_label(m) + (c->particles ? (m == Method::hybrid ? " particles" : "") : "");
      if (m == Method::hybrid && !c->particles) s.label = "hybrid cells";
      s.colour = m == Method::hybrid && c->particles ? k_particles_colour : method_colour(m);
      s.style = c->particles ? render::SeriesStyle::dots : render::SeriesStyle::steps;
      s.width = c->particles ? 5.0 : 2.0;
    }
    r.series.push_back(std::move(s));
  }
  write(path, r, compare, "lineout");
}

}  // namespace blast::tools
