// See colour_scale.hpp.
#include "render/colour_scale.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace blast::render {

std::optional<ColourScaleMap> range_of(std::span<const float> values, ColourScale scale) {
  float low = std::numeric_limits<float>::infinity();
  float high = -low;
  const bool log = scale == ColourScale::log;
#pragma omp parallel for reduction(min : low) reduction(max : high)
  for (std::size_t k = 0; k < values.size(); ++k) {
    const float v = values[k];
    if (!std::isfinite(v) || (log && !(v > 0.0f))) continue;
    low = std::min(low, v);
    high = std::max(high, v);
  }
  if (!(low <= high)) return std::nullopt;
  double lo = low, hi = high;
  if (!(hi > lo)) {  // a constant field: centre it in a range of +-10 % (or +-1 at zero)
    const double half = lo != 0.0 ? 0.1 * std::abs(lo) : 1.0;
    lo -= half;
    hi += half;
    if (log) lo = 0.5 * low, hi = 2.0 * high;
  }
  if (log) lo = std::max(lo, hi * std::pow(10.0, -k_log_decades));
  return ColourScaleMap{scale, lo, hi};
}

}  // namespace blast::render
