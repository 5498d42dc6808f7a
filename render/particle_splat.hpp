// Kernel-weighted splatting of particle quantities onto the pixels of a view, on the CPU (on
// llvmpipe this is far cheaper than drawing GL_POINTS: 1M points take about a second there).
//
// Every particle k spreads an amount a_k (mass, volume, volume x field, ...) over the pixel
// centres inside its kernel support with weights w_k(pixel) = W(r / h_k) / sum W, divided by
// the pixel area, so that its footprint integrates to exactly a_k whatever the pixel size
// (the sum runs over the whole support, inside the image or not). Along an axis where the
// support holds no pixel centre (h much smaller than a pixel) the particle's weight goes to the
// pixel that contains it.
// Hence sum over pixels of layer * pixel area = sum of the amounts of the particles inside the
// view: totals do not depend on the resolution (sarracen #49, py-sphviewer #16, yt #2571).
//
// Kernel: the Gaussian W = exp(-q^2) / (pi h^2), q = r / h, cut at q = 3 (paper Eq. 22, the
// SPH solver's default kernel). It is a product of 1D Gaussians, so a particle's weights cost
// O(width + height) of its footprint; being cut per axis, it keeps weights below 1.2e-4 of the
// peak in the corners beyond r = 3h where Eq. 22 is zero. The normalisation cancels in w_k.
#pragma once

#include <array>
#include <cmath>
#include <span>
#include <vector>

#include "render/view_window.hpp"

namespace blast::render {

inline constexpr double k_kernel_support = 3.0;  ///< in units of h, per axis

/// The kernel's shape exp(-t^2) tabulated in t^2 on [0, 9] (no exponential per pixel),
/// linearly interpolated: within 1e-6 of the exponential. The splat normalises each particle's
/// weights, so this cannot change totals.
class GaussianTable {
 public:
  static constexpr int k_intervals = 4096;
  GaussianTable() {
    for (int k = 0; k <= k_intervals + 1; ++k) {
      values_[k] = static_cast<float>(std::exp(-k * (k_support2 / k_intervals)));
    }
  }
  /// exp(-t^2) for |t| < 3, else 0.
  [[nodiscard]] float operator()(float t) const {
    const float t2 = t * t;
    if (!(t2 < static_cast<float>(k_support2))) return 0.0f;
    const float x = t2 * static_cast<float>(k_intervals / k_support2);
    const int k = static_cast<int>(x);
    return values_[k] + (x - static_cast<float>(k)) * (values_[k + 1] - values_[k]);
  }

 private:
  static constexpr double k_support2 = k_kernel_support * k_kernel_support;
  std::array<float, k_intervals + 2> values_{};
};

/// `channels` deposited fields over the pixels of a view, rows bottom-up.
struct SplatLayers {
  int width = 0, height = 0, channels = 0;
  double pixel_area = 0.0;
  std::vector<float> values;  ///< [channel][row][column]

  [[nodiscard]] float at(int channel, int column, int row) const {
    return values[(static_cast<std::size_t>(channel) * height + row) * width + column];
  }
};

/// Positions, smoothing lengths and amounts (amounts[k * channels + c]) of `count` particles.
struct SplatInput {
  std::size_t count = 0;
  const double* x = nullptr;
  const double* y = nullptr;
  const double* h = nullptr;
  int channels = 1;
  std::span<const float> amounts;
};

/// Splats in parallel (OpenMP): each thread owns a copy of the layers, which are summed in
/// thread order afterwards, so that the result is the same for the same thread count. Keeps its
/// buffers from frame to frame: a frame's tens of megabytes are not allocated (and page-faulted
/// in) again every time.
class Splatter {
 public:
  /// The layers stay valid until the next call.
  const SplatLayers& splat(const PixelMapping& mapping, const SplatInput& input);

 private:
  struct PixelParticle {
    float column, row, h_columns, h_rows;  ///< centre and smoothing length in pixels
  };
  void gather_in_bands(const PixelMapping& mapping, const SplatInput& input);

  std::vector<int> band_of_;
  std::vector<std::size_t> band_start_;
  std::vector<PixelParticle> particles_;     ///< in band order
  std::vector<float> amounts_;               ///< in band order
  std::vector<std::vector<float>> partial_;  ///< per thread after the first
  SplatLayers layers_;
  GaussianTable gaussian_;
};

/// One splat with a fresh Splatter (tests, one-off use).
[[nodiscard]] SplatLayers splat_particles(const PixelMapping& mapping, const SplatInput& input);

}  // namespace blast::render
