// See render_observer.hpp.
#include "render/render_observer.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>

#include "render/colormap.hpp"
#include "render/lineout/lineout_writer.hpp"
#include "render/ticks.hpp"
#include "render/view_window.hpp"
#include "scene/render_params.hpp"

namespace blast::render {
namespace {

constexpr int k_give_up_after = 3;  // consecutive frame failures

std::string step_text(long step) {
  char text[32];
  std::snprintf(text, sizeof text, "%06ld", step);
  return text;
}

std::string what_of(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "unknown error";
  }
}

}  // namespace

bool scene_wants_rendering(const Scene& scene) {
  return scene.render.frames || !scene.lineouts.empty();
}

RenderObserver::RenderObserver(const Scene& scene, RenderObserverOptions options)
    : scene_(scene), options_(std::move(options)) {
  if (scene_.render.frames) {
    frames_ = std::make_unique<FrameRenderer>(scene_.render, options_.context_factory);
  }
}

RenderObserver::~RenderObserver() = default;

std::ostream& RenderObserver::report() const {
  return options_.report ? *options_.report : std::cerr;
}

void RenderObserver::on_start(const RunView& view) {
  std::error_code error;
  if (scene_.render.frames) {
    std::filesystem::create_directories(options_.run_directory / "frames", error);
  }
  if (!scene_.lineouts.empty()) {
    std::filesystem::create_directories(options_.run_directory / "lineouts", error);
  }
  if (error)
    report() << "render: cannot create folders in " << options_.run_directory << ": "
             << error.message() << "\n";
  {
    const auto grid = view.simulation.grid();
    // A growing domain starts small: a lineout is checked against the domain it grows to.
    const GridGeometry geometry =
        grid && !scene_.growth.enabled ? *grid->geometry : domain_geometry(scene_.domain);
    for (const Lineout& l : scene_.lineouts) {
      const double outside = lineout_outside_fraction(l, geometry);
      if (outside > 0.0) {
        report() << "render: warning: lineout '" << l.name << "' lies "
                 << static_cast<int>(outside * 100 + 0.5)
                 << " % outside the domain; that part is not sampled\n";
      }
    }
  }
}

void RenderObserver::on_output(const RunView& view) {
  const auto start = std::chrono::steady_clock::now();
  if (frames_) write_frame(view);
  if (!scene_.lineouts.empty()) write_lineouts(view);
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void RenderObserver::write_frame(const RunView& view) {
  try {
    const auto grid = view.simulation.grid();  // none for SPH alone: particles only
    const auto particles = view.simulation.particles();
    const RemovedParticles& removed = removals_.update(particles ? &*particles : nullptr);
    const Frame& frame =
        frames_->render({scene_, grid, view.simulation.gas(), particles ? &*particles : nullptr,
                         &removed, view.time, view.step});
    const RenderControls& c = scene_.render;
    std::string view_text = "domain";
    if (c.view) {
      view_text = format_number((*c.view)[0]) + " " + format_number((*c.view)[1]) + " " +
                  format_number((*c.view)[2]) + " " + format_number((*c.view)[3]);
    }
    PngOptions png{
        c.png_compression,
        {{"Title", frame.title},
         {"Software", "blast " + options_.code_version},
         {"Build", options_.build},
         {"Renderer", frames_->context_description()},
         {"Scene name", scene_.name},
         {"Time", format_number(view.time, 17)},
         {"Step", std::to_string(view.step)},
         {"Field", std::string(render_field_name(c.field))},
         {"Scale", c.scale == ColourScale::log ? "log" : "linear"},
         {"Range", format_number(frame.scale.low, 17) + " " + format_number(frame.scale.high, 17)},
         {"Colormap", std::string(colormap_name(c.colormap)) + (c.colormap_reversed ? "_r" : "")},
         {"View", view_text},
         {"Scene", scene_.source_text}}};
    const auto path =
        options_.run_directory / "frames" /
        (std::string(render_field_name(c.field)) + "_" + step_text(view.step) + ".png");
    write_png(path, frame.image, png);
    ++frames_written_;
    frame_failures_in_a_row_ = 0;
  } catch (...) {
    ++failures_;
    ++frame_failures_in_a_row_;
    report() << "render: frame at step " << view.step << " (t = " << format_number(view.time)
             << ") failed: " << what_of(std::current_exception()) << "\n";
    const bool no_context = frames_->context_description().empty();
    if (no_context || frame_failures_in_a_row_ >= k_give_up_after) {
      report() << "render: no more frames in this run" << (no_context ? " (no OpenGL context)" : "")
               << "; the simulation goes on\n";
      frames_.reset();
    }
  }
}

void RenderObserver::write_lineouts(const RunView& view) {
  const auto grid = view.simulation.grid();
  const auto particles = view.simulation.particles();
  for (const Lineout& l : scene_.lineouts) {
    try {
      if (!lineout_font_) lineout_font_ = open_font(std::max(11, l.height / 32));
      const LineoutData data =
          sample_lineout(l, scene_, grid ? &*grid : nullptr, view.simulation.gas(),
                         particles ? &*particles : nullptr, view.time);
      const Image plot = lineout_plot(l, data, scene_.name, view.time, view.step, *lineout_font_);
      PngOptions png{scene_.render.png_compression,
                     {{"Title", scene_.name + " lineout " + l.name},
                      {"Software", "blast " + options_.code_version},
                      {"Scene name", scene_.name},
                      {"Time", format_number(view.time, 17)},
                      {"Step", std::to_string(view.step)},
                      {"Field", std::string(render_field_name(l.field))},
                      {"Scene", scene_.source_text}}};
      write_lineout_files(
          options_.run_directory / "lineouts" / (l.name + "_" + step_text(view.step)), l, data,
          plot, png);
      ++lineouts_written_;
    } catch (...) {
      ++failures_;
      report() << "render: lineout '" << l.name << "' at step " << view.step
               << " failed: " << what_of(std::current_exception()) << "\n";
    }
  }
}

void RenderObserver::on_finish(const RunView& view, const RunOutcome&) {
  char share[64] = "";
  if (view.wall_seconds > 0.0) {
    std::snprintf(share, sizeof share, " (%.1f %% of the run's %.3g s)",
                  100.0 * seconds_ / view.wall_seconds, view.wall_seconds);
  }
  report() << "render: " << frames_written_ << " frames, " << lineouts_written_
           << " lineout plots in " << format_number(seconds_, 3) << " s" << share;
  if (failures_ > 0) report() << ", " << failures_ << " failed";
  report() << "\n";
}

}  // namespace blast::render
