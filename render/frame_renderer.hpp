// One frame of the run: the grid field colour-mapped on the GPU (gl/field_pass), the particles
// splatted or drawn as points on the CPU (particle_layer), then title, colour bar and legend.
// The GL context is created on the first frame only, through a factory that tests can replace;
// the colour range is fixed by the scene, or taken from the first frame after t = 0 and kept, or
// taken from every frame.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "render/colormap.hpp"
#include "render/colour_scale.hpp"
#include "render/gl/field_pass.hpp"
#include "render/gl/gl_context.hpp"
#include "render/image.hpp"
#include "render/particle_layer.hpp"
#include "render/text/font.hpp"
#include "run/simulation.hpp"
#include "scene/scene.hpp"

namespace blast::render {

using GlContextFactory = std::function<std::unique_ptr<GlContext>(GlBackend)>;

/// Without a grid (SPH alone) the particles are the picture: coloured by the field, opaque.
struct FrameRequest {
  const Scene& scene;
  std::optional<GridView> grid;  ///< none for methods without a grid
  const IdealGas& gas;
  const ParticleView* particles = nullptr;    ///< null or empty: no particles
  const RemovedParticles* removed = nullptr;  ///< null: none
  double time = 0.0;
  long step = 0;
};

/// Seconds spent in the phases of one frame.
struct PhaseSeconds {
  double field = 0.0;        ///< cell values (and the automatic range)
  double particles = 0.0;    ///< splatting or points
  double gl = 0.0;           ///< uploads, draw, read-back (and context creation, once)
  double decorations = 0.0;  ///< title, colour bar, legend
};

/// Wall clock, and CPU time of the whole process (every thread, llvmpipe's included): on a
/// shared machine the CPU time is the steadier measure of the work.
struct FrameTimings {
  PhaseSeconds wall, cpu;
};

struct Frame {
  Image image;
  ColourScaleMap scale;  ///< the range used
  std::string title;
  FrameTimings timings;
};

class FrameRenderer {
 public:
  explicit FrameRenderer(const RenderControls& controls,
                         GlContextFactory context_factory = create_gl_context);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  /// The frame, valid until the next call (its buffers are reused from frame to frame). Throws
  /// std::runtime_error when the context cannot be made or GL fails.
  const Frame& render(const FrameRequest& request);

  /// Back end and GL version once a frame was drawn; empty before.
  [[nodiscard]] std::string context_description() const;

 private:
  [[nodiscard]] ColourScaleMap colour_range(const GridGeometry& geometry,
                                            const FrameRequest& request);

  RenderControls controls_;
  GlContextFactory context_factory_;
  Colormap colormap_;
  std::optional<Font> font_;
  std::optional<ColourScaleMap> first_range_;
  std::vector<float> cells_;
  ParticleLayer particles_;
  Frame frame_;
  // The pass uses the context: declared after it, so destroyed before it.
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<FieldPass> pass_;
};

}  // namespace blast::render
