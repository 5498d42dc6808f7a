// The physical window a frame shows and the mapping between it and the pixels of the plot
// area. Pixel (i, j) covers [i, i + 1) x [j, j + 1) in pixel units with j counted from the
// bottom (GL window coordinates); its centre is (i + 0.5, j + 0.5).
#pragma once

#include "fvm/grid.hpp"
#include "scene/render_controls.hpp"
#include "scene/scene.hpp"

namespace blast::render {

struct ViewWindow {
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  [[nodiscard]] double width() const { return x_max - x_min; }
  [[nodiscard]] double height() const { return y_max - y_min; }
};

/// The scene's [render] view, or the whole grid.
[[nodiscard]] ViewWindow frame_view(const RenderControls& controls, const GridGeometry& grid);

/// One cell covering the scene's domain: the geometry of a frame or lineout of a method without a
/// grid (SPH alone).
[[nodiscard]] GridGeometry domain_geometry(const Domain& domain);

struct PixelMapping {
  ViewWindow view;
  int width = 1, height = 1;  ///< pixels

  [[nodiscard]] double pixel_width() const { return view.width() / width; }
  [[nodiscard]] double pixel_height() const { return view.height() / height; }
  [[nodiscard]] double pixel_area() const { return pixel_width() * pixel_height(); }
  /// Continuous pixel coordinates of a physical point (bottom-up rows).
  [[nodiscard]] double column(double x) const { return (x - view.x_min) / pixel_width(); }
  [[nodiscard]] double row(double y) const { return (y - view.y_min) / pixel_height(); }
  /// Physical coordinates of the centre of pixel (i, j).
  [[nodiscard]] double x_center(int i) const { return view.x_min + (i + 0.5) * pixel_width(); }
  [[nodiscard]] double y_center(int j) const { return view.y_min + (j + 0.5) * pixel_height(); }
};

}  // namespace blast::render
