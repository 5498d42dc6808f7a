// The scene's [render] and [[lineout]] blocks as typed structs: what the in-situ renderer
// (render/) draws at every output. Pure data; the parameter lists, reader and writer are in
// scene/render_params.cpp, the drawing in render/. Defaults here must agree with the spec
// defaults there (a test checks it).
#pragma once

#include <array>
#include <optional>
#include <string>

namespace blast {

/// A scalar shown in a frame or along a lineout. `schlieren` is |grad rho| of the grid.
enum class RenderField {
  density,
  pressure,
  velocity_x,
  velocity_y,
  speed,
  internal_energy,  ///< specific internal energy e = p / ((gamma - 1) rho)
  schlieren,
};

enum class ColourScale { linear, log };
/// Without a fixed range: take it from the first frame after t = 0 and keep it (no flicker), or
/// from every frame.
enum class AutoRange { first_frame, every_frame };
enum class ColormapName { viridis, inferno, magma, coolwarm, grey };
/// How SPH particles are coloured: by region (active, boundary, injected, removed) or by the
/// frame's field, or not drawn.
enum class ParticleColouring { region, field, none };
/// splat: kernel-weighted deposit (totals independent of the image size); points: one square per
/// particle.
enum class ParticleMode { splat, points };
enum class GlBackend { automatic, osmesa, egl };

struct RenderControls {
  bool frames = false;  ///< frames/<field>_<step>.png at every output
  RenderField field = RenderField::density;
  ColourScale scale = ColourScale::linear;
  std::optional<std::array<double, 2>> range;  ///< fixed [low, high]; unset: automatic
  AutoRange auto_range = AutoRange::first_frame;
  ColormapName colormap = ColormapName::viridis;
  bool colormap_reversed = false;
  int width = 1024, height = 1024;            ///< pixels of the whole PNG
  std::optional<std::array<double, 4>> view;  ///< [x0, x1, y0, y1]; unset: the whole domain
  ParticleColouring particles = ParticleColouring::region;
  ParticleMode particle_mode = ParticleMode::splat;
  int point_size = 2;             ///< pixels, points mode
  double particle_opacity = 0.5;  ///< 0 transparent .. 1 opaque; 0.5 lets the field show
  bool cell_overlay = false;      ///< tint SPH boundary and active cells
  bool colour_bar = true;
  bool title = true;
  GlBackend backend = GlBackend::automatic;
  int png_compression = 1;  ///< zlib level 0..9; 1 is ~3x faster than 6 for ~10% more bytes
  friend bool operator==(const RenderControls&, const RenderControls&) = default;
};

/// One [[lineout]]: a field sampled along a segment, plotted and written as CSV.
struct Lineout {
  std::string name;  ///< file stem: lineouts/<name>_<step>.png; the parser fills a default
  std::array<double, 2> start{0.0, 0.0};
  std::array<double, 2> end{1.0, 0.0};
  RenderField field = RenderField::density;
  int samples = 0;  ///< points along the segment; 0: two per cell
  bool log_axis = false;
  /// SPH particles closer than this to the segment are plotted; unset: one cell size.
  std::optional<double> particle_distance;
  bool reference = true;  ///< plot the scene's analytic reference, when it has one
  int width = 800, height = 500;
  friend bool operator==(const Lineout&, const Lineout&) = default;
};

}  // namespace blast
