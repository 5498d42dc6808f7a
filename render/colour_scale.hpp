// From a field value to a position t in [0, 1] on the colour map: linear or log10 between a
// range, and the range itself when the scene does not fix it (finite values, positive ones for
// a log scale, widened when the field is constant so that the map stays defined).
#pragma once

#include <cmath>
#include <optional>
#include <span>

#include "scene/render_controls.hpp"

namespace blast::render {

inline constexpr double k_log_decades = 6.0;

struct ColourScaleMap {
  ColourScale scale = ColourScale::linear;
  double low = 0.0, high = 1.0;  ///< in field units (not log10)

  /// t for `value`: (v - low) / (high - low), or in log10; may fall outside [0, 1]. NaN for NaN;
  /// on a log scale, values <= 0 are below the range (t = -1).
  [[nodiscard]] double position(double value) const {
    if (scale == ColourScale::log) {
      if (std::isnan(value)) return value;
      if (!(value > 0.0)) return -1.0;
      return (std::log10(value) - std::log10(low)) / (std::log10(high) - std::log10(low));
    }
    return (value - low) / (high - low);
  }
};

/// The [low, high] of the finite values (positive ones on a log scale), made a valid range when
/// the values are constant or absent; nullopt if there is no usable value at all. A log range
/// spans at most k_log_decades decades below its maximum: round-off noise (a gradient of 1e-15
/// in a uniform region) would otherwise squeeze the whole picture into one colour.
[[nodiscard]] std::optional<ColourScaleMap> range_of(std::span<const float> values,
                                                     ColourScale scale);

}  // namespace blast::render
