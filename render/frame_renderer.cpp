// See frame_renderer.hpp. Steps of a frame:
//   1. the field on the interior cells (float) and the colour range;
//   2. the layout (plot area, colour bar) from the view's aspect and the tick labels;
//   3. the particle layer over the plot area;
//   4. the GL pass: colour map, cell overlay, particles, read-back;
//   5. title, colour bar and legend.
#include "render/frame_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "render/field_values.hpp"
#include "render/frame_decorations.hpp"
#include "render/frame_layout.hpp"
#include "render/region_colours.hpp"
#include "render/ticks.hpp"
#include "run/process_cpu_time.hpp"

namespace blast::render {
namespace {

using Clock = std::chrono::steady_clock;

/// Wall and process CPU time of one phase.
class PhaseTimer {
 public:
  PhaseTimer() : wall_(Clock::now()), cpu_(process_cpu_seconds()) {}
  /// Stores the time since the start (or the last lap) and starts again.
  void lap(double& wall, double& cpu) {
    const auto now = Clock::now();
    const double now_cpu = process_cpu_seconds();
    wall = std::chrono::duration<double>(now - wall_).count();
    cpu = now_cpu - cpu_;
    wall_ = now;
    cpu_ = now_cpu;
  }

 private:
  Clock::time_point wall_;
  double cpu_;
};

std::vector<LegendEntry> legend_entries(bool particles, bool removed, bool cells) {
  std::vector<LegendEntry> entries;
  if (particles) {
    entries.push_back({"active", k_active_colour});
    entries.push_back({"boundary", k_boundary_colour});
    entries.push_back({"injected", k_injected_colour});
    if (removed) entries.push_back({"removed", k_removed_colour});
  } else if (cells) {
    entries.push_back({"active cells", k_active_colour});
    entries.push_back({"boundary cells", k_boundary_colour});
  }
  return entries;
}

}  // namespace

FrameRenderer::FrameRenderer(const RenderControls& controls, GlContextFactory context_factory)
    : controls_(controls),
      context_factory_(std::move(context_factory)),
      colormap_(controls.colormap, controls.colormap_reversed) {}

FrameRenderer::~FrameRenderer() = default;

std::string FrameRenderer::context_description() const {
  return context_ ? context_->backend() + ": " + context_->description() : std::string();
}

ColourScaleMap FrameRenderer::colour_range(const GridGeometry& g, const FrameRequest& request) {
  if (controls_.range) return {controls_.scale, (*controls_.range)[0], (*controls_.range)[1]};
  if (controls_.auto_range == AutoRange::first_frame && first_range_) return *first_range_;
  // The cells the view shows.
  const ViewWindow view = frame_view(controls_, g);
  const int i0 = std::clamp(static_cast<int>(std::floor((view.x_min - g.x_min) / g.dx)), 0, g.nx);
  const int i1 = std::clamp(static_cast<int>(std::ceil((view.x_max - g.x_min) / g.dx)), 0, g.nx);
  const int j0 = std::clamp(static_cast<int>(std::floor((view.y_min - g.y_min) / g.dy)), 0, g.ny);
  const int j1 = std::clamp(static_cast<int>(std::ceil((view.y_max - g.y_min) / g.dy)), 0, g.ny);
  std::optional<ColourScaleMap> range;
  if (!request.grid) {
    // No grid: the range of the particles in the view.
    std::vector<float> shown;
    if (const ParticleView* p = request.particles) {
      for (std::size_t k = 0; k < p->count; ++k) {
        if (p->position_x[k] < view.x_min || p->position_x[k] > view.x_max ||
            p->position_y[k] < view.y_min || p->position_y[k] > view.y_max) {
          continue;
        }
        shown.push_back(static_cast<float>(particle_value(controls_.field, *p, k)));
      }
    }
    range = range_of(shown, controls_.scale);
  } else if (i0 == 0 && j0 == 0 && i1 == g.nx && j1 == g.ny) {
    range = range_of(cells_, controls_.scale);
  } else {
    std::vector<float> shown;
    shown.reserve(static_cast<std::size_t>(std::max(0, i1 - i0)) * std::max(0, j1 - j0));
    for (int j = j0; j < j1; ++j) {
      const float* row = cells_.data() + static_cast<std::size_t>(j) * g.nx;
      shown.insert(shown.end(), row + i0, row + i1);
    }
    range = range_of(shown, controls_.scale);
  }
  if (!range) {
    range = ColourScaleMap{controls_.scale, controls_.scale == ColourScale::log ? 0.1 : 0.0, 1.0};
  }
  // A blast's initial state is nearly uniform (a small charge in still air): its range would
  // saturate every later frame, so the range is kept from the first frame after t = 0.
  if (controls_.auto_range == AutoRange::first_frame && request.time > 0.0) first_range_ = range;
  return *range;
}

const Frame& FrameRenderer::render(const FrameRequest& request) {
  const GridGeometry g =
      request.grid ? *request.grid->geometry : domain_geometry(request.scene.domain);
  Frame& frame = frame_;
  frame.timings = {};
  const RenderControls& c = controls_;

  // 1.
  PhaseTimer timer;
  if (request.grid) {
    grid_field_values(*request.grid, request.gas, c.field, cells_);
  } else {
    cells_.clear();
  }
  frame.scale = colour_range(g, request);
  FrameTimings& t = frame.timings;
  timer.lap(t.wall.field, t.cpu.field);

  // 2.
  const bool decorated = c.title || c.colour_bar;
  if (decorated && !font_) font_ = open_font(frame_font_size(c.width, c.height));
  const std::vector<Tick> ticks =
      c.colour_bar ? colour_bar_ticks(frame.scale) : std::vector<Tick>{};
  FrameLayoutRequest layout_request{
      c.width, c.height, frame_view(c, g), c.title, c.colour_bar, font_ ? &*font_ : nullptr, {}};
  for (const Tick& t : ticks) layout_request.tick_labels.push_back(t.label);
  const FrameLayout layout = frame_layout(layout_request);
  const PixelMapping mapping{layout_request.view, layout.plot.width, layout.plot.height};

  // The layout counts with the decorations.
  timer.lap(t.wall.decorations, t.cpu.decorations);

  // 3.
  // Without a grid there is nothing under the particles: colour them by the field, opaque.
  const ParticleColouring colouring = !request.grid && c.particles == ParticleColouring::region
                                          ? ParticleColouring::field
                                          : c.particles;
  const double opacity = request.grid ? c.particle_opacity : 1.0;
  const bool with_particles =
      request.particles && request.particles->count > 0 && colouring != ParticleColouring::none;
  const RemovedParticles no_removed;
  const RemovedParticles& removed = request.removed ? *request.removed : no_removed;
  const std::vector<std::uint8_t>* particles = nullptr;
  if (with_particles || (!removed.x.empty() && colouring == ParticleColouring::region)) {
    const ParticleView empty;
    ParticleStyle style{colouring, c.particle_mode, c.point_size, opacity,
                        c.field,   &colormap_,      frame.scale};
    particles =
        &particles_.draw(mapping, with_particles ? *request.particles : empty, style, removed);
  }
  timer.lap(t.wall.particles, t.cpu.particles);

  // 4.
  if (!context_) {
    context_ = context_factory_(c.backend);
    if (!context_) throw std::runtime_error("no OpenGL context");
    pass_ = std::make_unique<FieldPass>(*context_);
  }
  FieldPassInput in;
  in.image_width = c.width;
  in.image_height = c.height;
  in.plot = layout.plot;
  in.cells = request.grid ? cells_.data() : nullptr;
  in.nx = g.nx;
  in.ny = g.ny;
  in.cell_scale_x = mapping.pixel_width() / g.dx;
  in.cell_scale_y = mapping.pixel_height() / g.dy;
  in.cell_offset_x = (mapping.view.x_min - g.x_min) / g.dx;
  in.cell_offset_y = (mapping.view.y_min - g.y_min) / g.dy;
  const bool overlay =
      c.cell_overlay && request.grid && request.grid->region && !request.grid->region->empty();
  in.regions = overlay ? request.grid->region->data() : nullptr;
  in.colormap = &colormap_;
  in.scale = frame.scale;
  in.particles = particles ? particles->data() : nullptr;
  in.background = k_frame_background;
  pass_->draw(in, frame.image);
  timer.lap(t.wall.gl, t.cpu.gl);

  // 5.
  frame.title = request.scene.name + "   " + field_label(c.field) +
                "   t = " + format_number(request.time) + "   step " + std::to_string(request.step);
  if (c.title) draw_title(frame.image, layout, *font_, frame.title);
  if (c.colour_bar) {
    const std::string label =
        field_label(c.field) + (c.scale == ColourScale::log ? " (log scale)" : "");
    draw_colour_bar(frame.image, layout, *font_, colormap_, frame.scale, ticks, label);
  }
  if (decorated) {
    const bool region_particles = with_particles && colouring == ParticleColouring::region;
    draw_legend(frame.image, layout.plot, *font_,
                legend_entries(region_particles, !removed.x.empty(), overlay));
  }
  double wall = 0.0, cpu = 0.0;
  timer.lap(wall, cpu);
  t.wall.decorations += wall;
  t.cpu.decorations += cpu;
  return frame;
}

}  // namespace blast::render
