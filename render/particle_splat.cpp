// See particle_splat.hpp. Steps:
//   1. every particle in pixel units (centre, h), those whose support is far from the image
//      dropped, the others gathered in bands of rows (a stable counting sort, in parallel), so that
//      consecutive particles touch neighbouring pixels and their data is read in order,
//      whatever order the simulation keeps them in (a random order costs several cache misses
//      per particle: 4x slower for 1M particles);
//   2. per particle, the 1D Gaussian weights of the columns and of the rows of its support and
//      their sums (the kernel is a product, so this is O(width + height), not O(width x height));
//      supports of up to 4 or 8 pixels per axis (the usual case: h of a pixel or less) in
//      fixed-size arrays, branch-free, and added to the image a whole vector a row; those of
//      at most 4 pixel centres per axis, the most common, in batches of 8 particles (SmallBatch:
//      spans and weights one particle a vector lane, then a fixed 4 x 4 block each), with the
//      same floats as one at a time;
//   3. the bands grouped in strips of rows taller than twice the particles' reach: all even
//      strips in parallel, then all odd ones, so that no two threads ever write one pixel and
//      every pixel sums its particles in one order, whatever the thread count (the same bytes
//      every time, without per-thread copies of the layers); the few particles that reach
//      further than a strip allows are splatted alone at the end;
//   4. a_k a_i b_j / (sum_i a_i sum_j b_j A_pixel) into the pixels of the support that are in
//      the image. Along an axis where the support holds no pixel centre (h much smaller than a
//      pixel), the whole weight goes to the pixel that holds the particle.
#include "render/particle_splat.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>

namespace blast::render {
namespace {

/// Rows per band of the locality sort.
constexpr int k_band_rows = 8;

/// Along an axis, supports of more pixels than this (a zoomed view) take the sum of their
/// weights from the integral, h sqrt(pi) erf(3), exact far below float precision there.
constexpr int k_max_summed = 4096;

/// Supports of at most this many pixel centres per axis take the fixed-size path.
constexpr int k_lanes = 8;

/// The pixels of one axis under a particle's support: [start, start + count) is the whole
/// support (or, for an `integral` one, only its part in the image), [first, last] its part in
/// the image (first > last: the footprint misses the image). `own`: the support holds no
/// pixel centre and the particle goes whole to the pixel under it.
struct AxisSpan {
  int first = 0, last = -1;
  int start = 0, count = 0;
  bool own = false, integral = false;
  [[nodiscard]] bool misses() const { return first > last; }
};

[[gnu::always_inline]] inline AxisSpan axis_span(float centre, float h, int size) {
  AxisSpan s;
  const bool positive = h > 0.0f;  // false for NaN
  const float reach = positive ? static_cast<float>(k_kernel_support) * h : 0.0f;
  // Far outside (or NaN): no pixel can be touched; also keeps the conversions below in range.
  if (!(centre + reach > -1.0f && centre - reach < static_cast<float>(size) + 1.0f)) return s;
  const float lo = std::ceil(centre - reach - 0.5f), hi = std::floor(centre + reach - 0.5f);
  if (!positive || !(lo <= hi)) {
    const float own = std::floor(centre);
    if (own >= 0.0f && own < static_cast<float>(size)) {
      s.first = s.last = s.start = static_cast<int>(own);
      s.count = 1;
      s.own = true;
    }
    return s;
  }
  s.first = static_cast<int>(std::max(lo, 0.0f));
  s.last = static_cast<int>(std::min(hi, static_cast<float>(size - 1)));
  if (s.misses()) return s;
  if (hi - lo >= static_cast<float>(k_max_summed)) {
    s.integral = true;
    s.start = s.first;
    s.count = s.last - s.first + 1;
    return s;
  }
  s.start = static_cast<int>(lo);
  s.count = static_cast<int>(hi - lo) + 1;
  return s;
}

/// One thread's weight arrays: fixed lanes for small supports, vectors for large ones.
struct Scratch {
  alignas(32) float columns_small[k_lanes];
  alignas(32) float rows_small[k_lanes];
  std::vector<float> columns_large, rows_large;
};

/// The weights of an axis of the support, and their sum over the whole support.
struct Weights {
  const float* start = nullptr;  ///< the weight of pixel span.start
  double sum = 0.0;
};

[[gnu::always_inline]] inline Weights axis_weights(const AxisSpan& s, float centre, float h,
                                                   float* small, std::vector<float>& large) {
  if (s.own) {
    small[0] = 1.0f;
    for (int k = 1; k < k_lanes; ++k) small[k] = 0.0f;
    return {small, 1.0};
  }
  const float inv_h = 1.0f / h;
  const float base = static_cast<float>(s.start) + 0.5f - centre;
  if (s.count <= k_lanes / 2) {
    // The usual case (h below about 2/3 of a pixel): half the lanes.
#pragma omp simd
    for (int k = 0; k < k_lanes / 2; ++k) {
      const float w = gaussian_shape((base + static_cast<float>(k)) * inv_h);
      small[k] = k < s.count ? w : 0.0f;
    }
    for (int k = k_lanes / 2; k < k_lanes; ++k) small[k] = 0.0f;
    const float sum = (small[0] + small[1]) + (small[2] + small[3]);
    return {small, sum};
  }
  if (s.count <= k_lanes) {
    // All lanes, those past the support zeroed: no branch and no reduction in the loop, so
    // that it vectorises; then a fixed-order sum.
#pragma omp simd
    for (int k = 0; k < k_lanes; ++k) {
      const float w = gaussian_shape((base + static_cast<float>(k)) * inv_h);
      small[k] = k < s.count ? w : 0.0f;
    }
    const float sum = ((small[0] + small[1]) + (small[2] + small[3])) +
                      ((small[4] + small[5]) + (small[6] + small[7]));
    return {small, sum};
  }
  if (large.size() < static_cast<std::size_t>(s.count)) large.resize(s.count);
  for (int k = 0; k < s.count; ++k) {
    large[k] = gaussian_shape((base + static_cast<float>(k)) * inv_h);
  }
  if (s.integral) {
    // Only the pixels in the image were weighed; the sum over the support is the integral.
    return {large.data(),
            static_cast<double>(h) * std::sqrt(std::numbers::pi) * std::erf(k_kernel_support)};
  }
  double sum = 0.0;
  for (int k = 0; k < s.count; ++k) sum += large[k];
  return {large.data(), sum};
}

/// Adds amount x wa[i] x wb[j] to the pixels of the footprint in the image.
[[gnu::always_inline]] inline void deposit(const AxisSpan& a, const Weights& wa, const AxisSpan& b,
                                           const Weights& wb, float amount, int width,
                                           float* layer) {
  if (a.count <= k_lanes / 2 && a.start >= 0 && a.start + k_lanes / 2 <= width) {
    float* at = layer + a.start;
    for (int j = b.first; j <= b.last; ++j) {
      const float row_amount = amount * wb.start[j - b.start];
      float* dst = at + static_cast<std::size_t>(j) * width;
      for (int i = 0; i < k_lanes / 2; ++i) dst[i] += row_amount * wa.start[i];
    }
    return;
  }
  if (a.count <= k_lanes && a.start >= 0 && a.start + k_lanes <= width) {
    // The lanes lie inside the rows: add all of them (zero past the support), one vector a row.
    float* at = layer + a.start;
    for (int j = b.first; j <= b.last; ++j) {
      const float row_amount = amount * wb.start[j - b.start];
      float* dst = at + static_cast<std::size_t>(j) * width;
      for (int i = 0; i < k_lanes; ++i) dst[i] += row_amount * wa.start[i];
    }
    return;
  }
  const float* column_weights = wa.start + (a.first - a.start);
  const int n = a.last - a.first + 1;
  float* at = layer + a.first;
  for (int j = b.first; j <= b.last; ++j) {
    const float row_amount = amount * wb.start[j - b.start];
    float* dst = at + static_cast<std::size_t>(j) * width;
    for (int i = 0; i < n; ++i) dst[i] += row_amount * column_weights[i];
  }
}

/// Particles per batch of the small-footprint path: one a lane of a vector.
constexpr int k_batch = 8;

/// The usual footprint, "small": the support holds 1 to k_side pixel centres along each axis
/// and the block of k_side x k_side pixels from its first one lies inside the image. A batch of
/// particles gets its spans, weights and scales lane by lane (one particle a lane, so that
/// these vectorise across particles), with the very operations of axis_span, axis_weights and
/// splat_one: the same floats. Its deposit adds the whole block, without a branch on the
/// support's size: the lanes and rows past the support weigh zero, and adding zero leaves a
/// pixel as it was, so the bytes are those of the general path (which the determinism test and
/// the images rely on).
struct SmallBatch {
  static constexpr int k_side = k_lanes / 2;
  enum Kind : int { general = 0, small = 1, empty = 2 };  ///< empty: the weights sum to 0
  alignas(64) float columns[k_side][k_batch];  ///< [pixel][particle] weights
  alignas(64) float rows[k_side][k_batch];
  alignas(32) int column[k_batch], row[k_batch];  ///< the block's lower-left pixel
  alignas(32) int kind[k_batch];
  alignas(64) double scale[k_batch];  ///< 1 / (sum of the weights x pixel area)
};

/// One axis of a particle of a batch (see SmallBatch): its first pixel and weights; false
/// unless the support is small along this axis.
[[gnu::always_inline]] inline bool small_axis(float centre, float h, int size, int lane,
                                              float (&weights)[SmallBatch::k_side][k_batch],
                                              int& first, float& sum) {
  constexpr int side = SmallBatch::k_side;
  // As axis_span: reach, then the first and last pixel centres under the support.
  const bool positive = h > 0.0f;  // false for NaN
  const float reach = positive ? static_cast<float>(k_kernel_support) * h : 0.0f;
  const float lo = std::ceil(centre - reach - 0.5f), hi = std::floor(centre + reach - 0.5f);
  // & rather than &&: no branch in the loop over a batch (which would keep it from vectorising).
  const bool small = positive & (lo <= hi) & (hi - lo < static_cast<float>(side)) & (lo >= 0.0f) &
                     (lo + static_cast<float>(side) <= static_cast<float>(size));
  const float start = small ? lo : 0.0f;  // in range for the conversion
  // As axis_weights.
  const float inv_h = 1.0f / (small ? h : 1.0f);
  const float base = static_cast<float>(static_cast<int>(start)) + 0.5f - centre;
  const float count = hi - lo + 1.0f;
  float w[side];
  // Unrolled, so that the caller's loop over the particles of a batch vectorises.
#pragma GCC unroll 4
  for (int k = 0; k < side; ++k) {
    const float wk = gaussian_shape((base + static_cast<float>(k)) * inv_h);
    w[k] = static_cast<float>(k) < count ? wk : 0.0f;
    weights[k][lane] = w[k];
  }
  sum = (w[0] + w[1]) + (w[2] + w[3]);
  first = static_cast<int>(start);
  return small;
}

/// Adds amount x column weight x row weight to the block of particle `lane` of a batch.
[[gnu::always_inline]] inline void deposit_small(const SmallBatch& batch, int lane, float amount,
                                                 int width, float* layer) {
  constexpr int side = SmallBatch::k_side;
  float columns[side];
  for (int i = 0; i < side; ++i) columns[i] = batch.columns[i][lane];
  float* at = layer + static_cast<std::size_t>(batch.row[lane]) * width + batch.column[lane];
  for (int j = 0; j < side; ++j) {
    const float row_amount = amount * batch.rows[j][lane];
    float* dst = at + static_cast<std::size_t>(j) * width;
    for (int i = 0; i < side; ++i) dst[i] += row_amount * columns[i];
  }
}

}  // namespace

void Splatter::gather(const PixelMapping& map, const SplatInput& in, int threads) {
  const int bands = (map.height + k_band_rows - 1) / k_band_rows;
  const auto channels = static_cast<std::size_t>(in.channels);
  const std::size_t per_particle = in.channel ? 1 : channels;
  const double to_columns = 1.0 / map.pixel_width(), to_rows = 1.0 / map.pixel_height();
  const double x0 = map.view.x_min, y0 = map.view.y_min;
  const auto width = static_cast<float>(map.width), height = static_cast<float>(map.height);
  auto pixel_particle = [&](std::size_t k) {
    return PixelParticle{static_cast<float>((in.x[k] - x0) * to_columns),
                         static_cast<float>((in.y[k] - y0) * to_rows),
                         static_cast<float>(in.h[k] * to_columns),
                         static_cast<float>(in.h[k] * to_rows)};
  };
  counts_.assign(static_cast<std::size_t>(threads) * bands, 0);
  band_of_.resize(in.count);
  // Sized for all: no allocation inside the parallel region.
  particles_.resize(in.count);
  amounts_.resize(in.count * per_particle);
  channel_.resize(in.channel ? in.count : 0);
  band_start_.assign(static_cast<std::size_t>(bands) + 1, 0);
  std::size_t total = 0;
  float max_reach = 0.0f;
#pragma omp parallel num_threads(threads) reduction(max : max_reach)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t k0 = in.count * t / threads, k1 = in.count * (t + 1) / threads;
    std::size_t* mine = &counts_[t * bands];
    int* const band_of = band_of_.data();
    // The bands (a loop that vectorises), then their counts.
#pragma omp simd reduction(max : max_reach)
    for (std::size_t k = k0; k < k1; ++k) {
      // A cheap test here (the exact one is the splat's): no pixel within the support's reach
      // (or NaN). The band is the row of the centre, inside the image.
      const PixelParticle p = pixel_particle(k);
      const float reach_c = static_cast<float>(k_kernel_support) * std::max(p.h_columns, 0.0f);
      const float reach_r = static_cast<float>(k_kernel_support) * std::max(p.h_rows, 0.0f);
      const bool near = (p.column + reach_c > -1.0f) & (p.column - reach_c < width + 1.0f) &
                        (p.row + reach_r > -1.0f) & (p.row - reach_r < height + 1.0f);
      const float row = near ? std::clamp(p.row, 0.0f, height - 1.0f) : 0.0f;
      band_of[k] = near ? static_cast<int>(row) / k_band_rows : -1;
      max_reach = std::max(max_reach, near ? reach_r : 0.0f);
    }
    for (std::size_t k = k0; k < k1; ++k) {
      if (band_of[k] >= 0) ++mine[band_of[k]];
    }
#pragma omp barrier
#pragma omp single
    {
      // Band by band, thread by thread: the input order within a band (a stable sort).
      std::size_t offset = 0;
      for (int band = 0; band < bands; ++band) {
        band_start_[band] = offset;
        for (int u = 0; u < threads; ++u) {
          std::size_t& c = counts_[static_cast<std::size_t>(u) * bands + band];
          const std::size_t n = c;
          c = offset;
          offset += n;
        }
      }
      total = offset;
      band_start_[bands] = offset;
    }
    for (std::size_t k = k0; k < k1; ++k) {
      if (band_of_[k] < 0) continue;
      const std::size_t at = mine[band_of_[k]]++;
      particles_[at] = pixel_particle(k);
      // Not std::copy_n: a library call for every particle.
      const float* from = &in.amounts[k * per_particle];
      float* to = &amounts_[at * per_particle];
      if (per_particle == 1) {
        to[0] = from[0];
      } else if (per_particle == 2) {
        to[0] = from[0];
        to[1] = from[1];
      } else {
        std::copy_n(from, per_particle, to);
      }
      if (in.channel) channel_[at] = in.channel[k];
    }
  }
  particles_.resize(total);
  max_reach_rows_ = max_reach;
}

const SplatLayers& Splatter::splat(const PixelMapping& map, const SplatInput& in) {
  const std::size_t per_particle = in.channel ? 1 : static_cast<std::size_t>(in.channels);
  if (in.amounts.size() != in.count * per_particle) {
    throw std::invalid_argument(in.channel ? "splat: amounts must hold one value per particle"
                                           : "splat: amounts must hold count x channels values");
  }
  if (in.channels < 1) throw std::invalid_argument("splat: at least one channel");
  if (in.channel) {
    for (std::size_t k = 0; k < in.count; ++k) {
      if (in.channel[k] >= in.channels) throw std::invalid_argument("splat: channel out of range");
    }
  }
  const std::size_t plane = static_cast<std::size_t>(map.width) * map.height;
  const std::size_t size = plane * static_cast<std::size_t>(in.channels);
  layers_.width = map.width;
  layers_.height = map.height;
  layers_.channels = in.channels;
  layers_.pixel_area = map.pixel_area();
  layers_.values.resize(size);

  const int threads =
      std::max(1, std::min(omp_get_max_threads(), static_cast<int>(in.count / 4096 + 1)));
  // 1.
  gather(map, in, threads);

  // 3. The strips: whole bands, taller than twice the reach of the particles (at least 4 bands),
  // but at least 8 strips (4 a phase); particles that reach further wait for the end. Nothing
  // here depends on the thread count, so neither do the bytes.
  const int bands = (map.height + k_band_rows - 1) / k_band_rows;
  const float wanted_rows = 2.0f * max_reach_rows_ + 4.0f;  // inf or huge: capped below
  int strip_bands = wanted_rows < static_cast<float>(map.height)
                        ? std::max(4, static_cast<int>(std::ceil(wanted_rows / k_band_rows)))
                        : bands;
  strip_bands = std::max(1, std::min(strip_bands, bands / 8));
  const int strips = (bands + strip_bands - 1) / strip_bands;
  // Rows a strip's particle may reach without touching the next strip but one.
  const float parallel_reach = 0.5f * static_cast<float>(strip_bands * k_band_rows) - 1.0f;

  const double pixel_area = map.pixel_area();
  const int channels = in.channels;
  const bool one_channel = in.channel != nullptr;
  float* const out = layers_.values.data();
  auto splat_one = [&](std::size_t k, Scratch& scratch) {
    // 2.
    const PixelParticle& p = particles_[k];
    const AxisSpan a = axis_span(p.column, p.h_columns, map.width);
    const AxisSpan b = axis_span(p.row, p.h_rows, map.height);
    if (a.misses() || b.misses()) return;
    const Weights wa =
        axis_weights(a, p.column, p.h_columns, scratch.columns_small, scratch.columns_large);
    const Weights wb = axis_weights(b, p.row, p.h_rows, scratch.rows_small, scratch.rows_large);
    if (!(wa.sum > 0.0) || !(wb.sum > 0.0)) return;
    // 4.
    const double scale = 1.0 / (wa.sum * wb.sum * pixel_area);
    const int c_begin = one_channel ? channel_[k] : 0;
    const int c_end = one_channel ? c_begin + 1 : channels;
    const float* amount = &amounts_[one_channel ? k : k * channels];
    for (int c = c_begin; c < c_end; ++c) {
      const auto amount_c = static_cast<float>(amount[c - c_begin] * scale);
      if (amount_c == 0.0f) continue;
      deposit(a, wa, b, wb, amount_c, map.width, out + static_cast<std::size_t>(c) * plane);
    }
  };
  auto far_reaching = [&](std::size_t k) {
    return !(static_cast<float>(k_kernel_support) * particles_[k].h_rows < parallel_reach);
  };
  // Particles [k0, k0 + k_batch): small footprints (the usual case) by the batch path, the
  // others one by one; the same order, hence the same sums, as splat_one alone.
  auto splat_batch = [&](std::size_t k0, SmallBatch& batch, Scratch& scratch, bool& any_far) {
    const PixelParticle* const p = &particles_[k0];
#pragma omp simd
    for (int l = 0; l < k_batch; ++l) {
      int column = 0, row = 0;
      float column_sum = 0.0f, row_sum = 0.0f;
      const bool small_c =
          small_axis(p[l].column, p[l].h_columns, map.width, l, batch.columns, column, column_sum);
      const bool small_r =
          small_axis(p[l].row, p[l].h_rows, map.height, l, batch.rows, row, row_sum);
      const bool weighed = (column_sum > 0.0f) & (row_sum > 0.0f);
      batch.column[l] = column;
      batch.row[l] = row;
      batch.kind[l] = !(small_c & small_r) ? SmallBatch::general
                      : weighed             ? SmallBatch::small
                                            : SmallBatch::empty;
      batch.scale[l] = 1.0 / (static_cast<double>(weighed ? column_sum : 1.0f) *
                              static_cast<double>(weighed ? row_sum : 1.0f) * pixel_area);
    }
    for (int l = 0; l < k_batch; ++l) {
      const std::size_t k = k0 + static_cast<std::size_t>(l);
      if (far_reaching(k)) {
        any_far = true;
        continue;
      }
      if (batch.kind[l] == SmallBatch::empty) continue;
      if (batch.kind[l] == SmallBatch::small) {
        const int c_begin = one_channel ? channel_[k] : 0;
        const int c_end = one_channel ? c_begin + 1 : channels;
        const float* amount = &amounts_[one_channel ? k : k * channels];
        bool finite = true;
        for (int c = c_begin; c < c_end; ++c) {
          finite = finite && std::isfinite(static_cast<float>(amount[c - c_begin] * batch.scale[l]));
        }
        if (finite) {
          for (int c = c_begin; c < c_end; ++c) {
            const auto amount_c = static_cast<float>(amount[c - c_begin] * batch.scale[l]);
            if (amount_c == 0.0f) continue;
            deposit_small(batch, l, amount_c, map.width, out + static_cast<std::size_t>(c) * plane);
          }
          continue;
        }
        // Not finite: the general path, whose lanes past the support are not added.
      }
      splat_one(k, scratch);
    }
  };

  bool any_far = false;
  const auto rows = static_cast<std::ptrdiff_t>(channels) * map.height;
#pragma omp parallel num_threads(threads) reduction(|| : any_far)
  {
#pragma omp for schedule(static)
    for (std::ptrdiff_t r = 0; r < rows; ++r) {
      std::memset(out + static_cast<std::size_t>(r) * map.width, 0, map.width * sizeof(float));
    }
    Scratch scratch;
    SmallBatch batch;
    for (int phase = 0; phase < 2; ++phase) {
      // Strips of one parity touch disjoint rows: any thread may take any of them (dynamic:
      // a thread the machine holds up does not hold up the frame), and each pixel still sums
      // its particles in one order. The implied barrier ends the phase.
      const int count = (strips - phase + 1) / 2;
#pragma omp for schedule(dynamic, 1)
      for (int q = 0; q < count; ++q) {
        const int strip = phase + 2 * q;
        const std::size_t k0 = band_start_[static_cast<std::size_t>(strip) * strip_bands];
        const std::size_t k1 =
            band_start_[static_cast<std::size_t>(std::min(bands, (strip + 1) * strip_bands))];
        std::size_t k = k0;
        for (; k + k_batch <= k1; k += k_batch) splat_batch(k, batch, scratch, any_far);
        for (; k < k1; ++k) {
          if (far_reaching(k)) {
            any_far = true;
            continue;
          }
          splat_one(k, scratch);
        }
      }
    }
  }
  if (any_far) {
    Scratch scratch;
    for (std::size_t k = 0; k < particles_.size(); ++k) {
      if (far_reaching(k)) splat_one(k, scratch);
    }
  }
  return layers_;
}

SplatLayers splat_particles(const PixelMapping& map, const SplatInput& in) {
  Splatter splatter;
  return splatter.splat(map, in);
}

}  // namespace blast::render
