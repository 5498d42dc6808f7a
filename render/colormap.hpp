// Perceptual colour maps as 256-entry lookup tables: viridis, inferno and magma (Smith & van der
// Walt 2015, the matplotlib tables, CC0), Moreland's cool-warm diverging map (Moreland 2009,
// "Diverging Color Maps for Scientific Visualization", ISVC) and a linear grey ramp. The same
// table colours the field on the GPU, the particles and the colour bar on the CPU, so the three
// always agree.
#pragma once

#include <array>
#include <string_view>

#include "render/image.hpp"
#include "scene/render_controls.hpp"

namespace blast::render {

class Colormap {
 public:
  static constexpr int k_size = 256;

  explicit Colormap(ColormapName name, bool reversed = false);

  /// The entry for t in [0, 1] (clamped): index round(t * 255). NaN gives entry 0.
  [[nodiscard]] Rgba at(double t) const { return table_[index(t)]; }
  [[nodiscard]] static int index(double t) {
    if (!(t > 0.0)) return 0;
    if (t >= 1.0) return k_size - 1;
    return static_cast<int>(t * (k_size - 1) + 0.5);
  }
  [[nodiscard]] const std::array<Rgba, k_size>& table() const { return table_; }
  [[nodiscard]] ColormapName name() const { return name_; }

 private:
  ColormapName name_;
  std::array<Rgba, k_size> table_{};
};

/// "viridis", "inferno", "magma", "coolwarm", "grey".
[[nodiscard]] std::string_view colormap_name(ColormapName name);

/// CIE L* (0..100) of an sRGB colour; for tests of perceptual order.
[[nodiscard]] double lightness(Rgba colour);

}  // namespace blast::render
