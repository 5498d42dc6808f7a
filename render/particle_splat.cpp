// See particle_splat.hpp. Steps:
//   1. every particle in pixel units (centre, h), gathered in bands of rows (a stable counting
//      sort), so that consecutive particles touch neighbouring pixels and their data is read
//      in order, whatever order the simulation keeps them in (a random order costs several
//      cache misses per particle: 4x slower for 1M particles);
//   2. per particle, the 1D Gaussian weights of the columns and of the rows of its support and
//      their sums (the kernel is a product, so this is O(width + height), not O(width x height));
//   3. a_k a_i b_j / (sum_i a_i sum_j b_j A_pixel) into the pixels of the support that are in
//      the image. Along an axis where the support holds no pixel centre (h much smaller than a
//      pixel), the whole weight goes to the pixel that holds the particle.
#include "render/particle_splat.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>

namespace blast::render {
namespace {

/// Rows per band of the locality sort.
constexpr int k_band_rows = 8;

/// Along an axis, supports of more pixels than this (a zoomed view) take the sum of their
/// weights from the integral, h sqrt(pi) erf(3), exact far below float precision there.
constexpr int k_max_summed = 4096;

/// The weights of one axis: pixels [first, last] (clipped to [0, size)) with weights
/// weights[offset + i - first]; `sum` over the whole support, inside the image or not.
/// `first > last` when the footprint misses the image along this axis.
struct AxisWeights {
  int first = 0, last = -1;
  std::size_t offset = 0;
  double sum = 0.0;
};

/// The Gaussian at t = (i + 0.5 - centre) / h for `count` consecutive pixels from i = start;
/// returns their sum.
double gaussians(const GaussianTable& gaussian, float centre, float h, int start, int count,
                 float* out) {
  const float inv_h = 1.0f / h;
  double sum = 0.0;
  for (int k = 0; k < count; ++k) {
    out[k] = gaussian((static_cast<float>(start + k) + 0.5f - centre) * inv_h);
    sum += out[k];
  }
  return sum;
}

AxisWeights axis_weights(const GaussianTable& gaussian, float centre, float h, int size,
                         std::vector<float>& weights) {
  AxisWeights a;
  const float reach = static_cast<float>(k_kernel_support) * h;
  const int i0 = static_cast<int>(std::ceil(centre - reach - 0.5f));
  const int i1 = static_cast<int>(std::floor(centre + reach - 0.5f));
  if (!(h > 0.0f) || i1 < i0) {
    // No pixel centre in the support: all in the pixel that holds the centre.
    const int own = static_cast<int>(std::floor(centre));
    a.sum = 1.0;
    if (own >= 0 && own < size) {
      a.first = a.last = own;
      weights[0] = 1.0f;
    }
    return a;
  }
  a.first = std::max(i0, 0);
  a.last = std::min(i1, size - 1);
  if (a.first > a.last) return a;
  const int count = i1 - i0 + 1;
  if (count > k_max_summed) {
    // Only the pixels in the image, and the sum from the integral.
    const int shown = a.last - a.first + 1;
    if (weights.size() < static_cast<std::size_t>(shown)) weights.resize(shown);
    gaussians(gaussian, centre, h, a.first, shown, weights.data());
    a.sum = h * std::sqrt(std::numbers::pi) * std::erf(k_kernel_support);
    return a;
  }
  if (weights.size() < static_cast<std::size_t>(count)) weights.resize(count);
  a.sum = gaussians(gaussian, centre, h, i0, count, weights.data());
  a.offset = static_cast<std::size_t>(a.first - i0);
  return a;
}

/// A particle in pixel units: centre and smoothing length along columns and rows.
struct PixelParticle {
  float column, row, h_columns, h_rows;
};

struct ThreadBuffers {
  std::vector<float> columns = std::vector<float>(64), rows = std::vector<float>(64);
};

void splat_one(const PixelMapping& map, const GaussianTable& gaussian, const PixelParticle& p,
               const float* amount, int channels, ThreadBuffers& buffers, float* out) {
  const AxisWeights a = axis_weights(gaussian, p.column, p.h_columns, map.width, buffers.columns);
  if (a.first > a.last) return;
  const AxisWeights b = axis_weights(gaussian, p.row, p.h_rows, map.height, buffers.rows);
  if (b.first > b.last || !(a.sum > 0.0) || !(b.sum > 0.0)) return;
  const double scale = 1.0 / (a.sum * b.sum * map.pixel_area());
  const std::size_t plane = static_cast<std::size_t>(map.width) * map.height;
  const float* column_weights = buffers.columns.data() + a.offset;
  const float* row_weights = buffers.rows.data() + b.offset;
  const int n = a.last - a.first + 1;
  for (int c = 0; c < channels; ++c) {
    const auto amount_c = static_cast<float>(amount[c] * scale);
    if (amount_c == 0.0f) continue;
    float* layer = out + c * plane + a.first;
    for (int j = b.first; j <= b.last; ++j) {
      const float row_amount = amount_c * row_weights[j - b.first];
      float* dst = layer + static_cast<std::size_t>(j) * map.width;
      for (int i = 0; i < n; ++i) dst[i] += row_amount * column_weights[i];
    }
  }
}

}  // namespace

void Splatter::gather_in_bands(const PixelMapping& map, const SplatInput& in) {
  const int bands = (map.height + k_band_rows - 1) / k_band_rows + 2;  // + below and above
  band_of_.resize(in.count);
  band_start_.assign(static_cast<std::size_t>(bands) + 1, 0);
  for (std::size_t k = 0; k < in.count; ++k) {
    const double row = map.row(in.y[k]);
    const int band = !(row >= 0.0)       ? 0  // below the image, or NaN
                     : row >= map.height ? bands - 1
                                         : 1 + static_cast<int>(row) / k_band_rows;
    band_of_[k] = band;
    ++band_start_[static_cast<std::size_t>(band) + 1];
  }
  for (int b = 0; b < bands; ++b) band_start_[b + 1] += band_start_[b];
  const auto channels = static_cast<std::size_t>(in.channels);
  particles_.resize(in.count);
  amounts_.resize(in.count * channels);
  const double to_columns = 1.0 / map.pixel_width(), to_rows = 1.0 / map.pixel_height();
  for (std::size_t k = 0; k < in.count; ++k) {
    const std::size_t at = band_start_[static_cast<std::size_t>(band_of_[k])]++;
    particles_[at] = {static_cast<float>(map.column(in.x[k])), static_cast<float>(map.row(in.y[k])),
                      static_cast<float>(in.h[k] * to_columns),
                      static_cast<float>(in.h[k] * to_rows)};
    std::copy_n(&in.amounts[k * channels], channels, &amounts_[at * channels]);
  }
}

const SplatLayers& Splatter::splat(const PixelMapping& map, const SplatInput& in) {
  if (in.amounts.size() != in.count * static_cast<std::size_t>(in.channels)) {
    throw std::invalid_argument("splat: amounts must hold count x channels values");
  }
  const std::size_t size =
      static_cast<std::size_t>(map.width) * map.height * static_cast<std::size_t>(in.channels);
  layers_.width = map.width;
  layers_.height = map.height;
  layers_.channels = in.channels;
  layers_.pixel_area = map.pixel_area();
  // 1.
  gather_in_bands(map, in);

  const int threads =
      std::max(1, std::min(omp_get_max_threads(), static_cast<int>(in.count / 4096 + 1)));
  partial_.resize(static_cast<std::size_t>(threads - 1));
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    std::vector<float>& mine = t == 0 ? layers_.values : partial_[static_cast<std::size_t>(t - 1)];
    mine.resize(size);
    std::fill(mine.begin(), mine.end(), 0.0f);
    ThreadBuffers buffers;
    const auto n = static_cast<std::ptrdiff_t>(in.count);
#pragma omp for schedule(static)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
      // 2. and 3.
      const auto at = static_cast<std::size_t>(k);
      splat_one(map, gaussian_,
                {particles_[at].column, particles_[at].row, particles_[at].h_columns,
                 particles_[at].h_rows},
                &amounts_[at * in.channels], in.channels, buffers, mine.data());
    }
  }
  // Summed in thread order: the same bytes for the same thread count.
  float* dst = layers_.values.data();
  for (int t = 1; t < threads; ++t) {
    const float* src = partial_[static_cast<std::size_t>(t - 1)].data();
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < size; ++k) dst[k] += src[k];
  }
  return layers_;
}

SplatLayers splat_particles(const PixelMapping& map, const SplatInput& in) {
  Splatter splatter;
  return splatter.splat(map, in);
}

}  // namespace blast::render
