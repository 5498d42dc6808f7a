// The SPH particles of a frame as one premultiplied RGBA layer over the plot area (rows
// bottom-up, ready for the GL field pass): splatted with the kernel (particle_splat) or drawn
// as squares, coloured by region or by the frame's field, plus markers where particles were
// removed since the last frame.
#pragma once

#include <cstdint>
#include <vector>

#include "render/colormap.hpp"
#include "render/colour_scale.hpp"
#include "render/particle_splat.hpp"
#include "render/view_window.hpp"
#include "run/simulation.hpp"

namespace blast::render {

struct ParticleStyle {
  ParticleColouring colouring = ParticleColouring::region;
  ParticleMode mode = ParticleMode::splat;
  int point_size = 2;
  double opacity = 0.5;
  RenderField field = RenderField::density;
  const Colormap* colormap = nullptr;  ///< for colouring by field
  ColourScaleMap scale;                ///< for colouring by field
};

/// Last known positions of particles removed since the previous frame.
struct RemovedParticles {
  std::vector<double> x, y;
};

/// Draws the layer, keeping its buffers (and the splatter's) from frame to frame.
class ParticleLayer {
 public:
  /// mapping.width * mapping.height * 4 bytes, premultiplied alpha, row 0 at the bottom; valid
  /// until the next call.
  const std::vector<std::uint8_t>& draw(const PixelMapping& mapping, const ParticleView& particles,
                                        const ParticleStyle& style,
                                        const RemovedParticles& removed);

 private:
  void draw_points(const PixelMapping& mapping, const ParticleView& particles,
                   const ParticleStyle& style);
  void draw_splats(const PixelMapping& mapping, const ParticleView& particles,
                   const ParticleStyle& style);

  Splatter splatter_;
  std::vector<float> amounts_;
  std::vector<std::uint8_t> channel_;  ///< region channel per particle
  std::vector<std::uint8_t> rgba_;
};

/// One layer with a fresh ParticleLayer (tests, one-off use).
[[nodiscard]] std::vector<std::uint8_t> particle_layer(const PixelMapping& mapping,
                                                       const ParticleView& particles,
                                                       const ParticleStyle& style,
                                                       const RemovedParticles& removed);

}  // namespace blast::render
