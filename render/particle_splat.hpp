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

#include <bit>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "render/view_window.hpp"

namespace blast::render {

inline constexpr double k_kernel_support = 3.0;  ///< in units of h, per axis

/// The kernel's shape exp(-t^2) for |t| < 3, else 0: exp2 of -t^2 log2(e) split into an
/// integer power (built in the exponent bits) and a fraction in [-1/2, 1/2] (the Cephes exp2f
/// polynomial), within 1e-6 of the exponential. Branch-free and table-free, so that a loop over
/// a footprint vectorises. The splat normalises each particle's weights, so this cannot change
/// totals.
[[nodiscard]] inline float gaussian_shape(float t) {
  constexpr float k_support2 = static_cast<float>(k_kernel_support * k_kernel_support);
  const float t2 = t * t;
  const float x = -(t2 < k_support2 ? t2 : k_support2) * 1.44269504088896341f;  // NaN: the cut
  constexpr float k_round = 12582912.0f;  // 1.5 x 2^23: adding it rounds |x| < 2^22 to integers
  const float n = (x + k_round) - k_round;
  const float f = x - n;
  float p = 1.535336188319500e-4f;
  p = p * f + 1.339887440266574e-3f;
  p = p * f + 9.618437357674640e-3f;
  p = p * f + 5.550332471162809e-2f;
  p = p * f + 2.402264791363012e-1f;
  p = p * f + 6.931472028550421e-1f;
  const float fraction = 1.0f + p * f;                                                  // 2^f
  const auto power = std::bit_cast<float>((static_cast<std::int32_t>(n) + 127) << 23);  // 2^n
  return t2 < k_support2 ? fraction * power : 0.0f;
}

/// `channels` deposited fields over the pixels of a view, rows bottom-up.
struct SplatLayers {
  int width = 0, height = 0, channels = 0;
  double pixel_area = 0.0;
  std::vector<float> values;  ///< [channel][row][column]

  [[nodiscard]] float at(int channel, int column, int row) const {
    return values[(static_cast<std::size_t>(channel) * height + row) * width + column];
  }
};

/// Positions, smoothing lengths and amounts of `count` particles: particle k deposits
/// amounts[k * channels + c] into channel c, or, when `channel` is set, amounts[k] into channel
/// channel[k] alone (one quantity per particle sorted into channels, as the SPH regions).
struct SplatInput {
  std::size_t count = 0;
  const double* x = nullptr;
  const double* y = nullptr;
  const double* h = nullptr;
  int channels = 1;
  std::span<const float> amounts;
  const std::uint8_t* channel = nullptr;  ///< null: every particle has `channels` amounts
};

/// Splats in parallel (OpenMP) over strips of rows, even strips at once and then odd ones (see
/// particle_splat.cpp): every pixel sums its particles in one order, so the result is the same
/// bytes whatever the thread count. Keeps its buffers from frame to frame: a frame's tens of
/// megabytes are not allocated (and page-faulted in) again every time.
class Splatter {
 public:
  /// The layers stay valid until the next call.
  const SplatLayers& splat(const PixelMapping& mapping, const SplatInput& input);

 private:
  /// A particle in pixel units: centre and smoothing length along columns and rows.
  struct PixelParticle {
    float column, row, h_columns, h_rows;
  };
  void gather(const PixelMapping& mapping, const SplatInput& input, int threads);

  std::vector<std::size_t> counts_;       ///< [thread][band], then their start offsets
  std::vector<int> band_of_;              ///< per input particle; -1: far from the image
  std::vector<std::size_t> band_start_;   ///< first particle of each band, and the end
  std::vector<PixelParticle> particles_;  ///< those near the image, in band order
  std::vector<float> amounts_;            ///< in band order
  std::vector<std::uint8_t> channel_;     ///< in band order (with SplatInput::channel)
  float max_reach_rows_ = 0.0f;           ///< of the particles near the image, in rows
  SplatLayers layers_;
};

/// One splat with a fresh Splatter (tests, one-off use).
[[nodiscard]] SplatLayers splat_particles(const PixelMapping& mapping, const SplatInput& input);

}  // namespace blast::render
