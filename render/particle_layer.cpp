// See particle_layer.hpp. In splat mode the layer's coverage is the Shepard sum
// S = sum_k V_k W_k (V = m / rho), which is 1 inside a well-sampled particle region and falls
// to 0 across its edge: alpha = opacity * min(1, 2 S) shows the SPH region's extent honestly.
#include "render/particle_layer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "render/field_values.hpp"
#include "render/particle_splat.hpp"
#include "render/region_colours.hpp"

namespace blast::render {
namespace {

constexpr Rgba k_region_colour[3] = {k_active_colour, k_boundary_colour, k_injected_colour};

int region_channel(std::int8_t region) {
  switch (static_cast<ParticleRegion>(region)) {
    case ParticleRegion::boundary:
      return 1;
    case ParticleRegion::injected:
      return 2;
    case ParticleRegion::active:
      break;
  }
  return 0;
}

/// A byte from a value in [0, 255.5): round half up without a library call (the compositing
/// runs a million times a frame). Float: a byte needs far less than its 24 bits.
std::uint8_t to_byte(float v) {
  return static_cast<std::uint8_t>(v + 0.5f);
}

/// Premultiplied RGBA of colour c at opacity alpha.
std::array<std::uint8_t, 4> premultiplied(Rgba c, float alpha) {
  return {to_byte(c.r * alpha), to_byte(c.g * alpha), to_byte(c.b * alpha),
          to_byte(255.0f * alpha)};
}

void put(std::vector<std::uint8_t>& layer, int width, int height, int i, int j,
         const std::array<std::uint8_t, 4>& value) {
  if (i < 0 || j < 0 || i >= width || j >= height) return;
  std::memcpy(&layer[(static_cast<std::size_t>(j) * width + i) * 4], value.data(), 4);
}

Rgba particle_colour(const ParticleView& p, std::size_t k, const ParticleStyle& style) {
  if (style.colouring == ParticleColouring::region) {
    return k_region_colour[region_channel(p.region ? p.region[k] : 2)];
  }
  return style.colormap->at(style.scale.position(particle_value(style.field, p, k)));
}

/// A small cross at each removed particle.
void draw_removed(const PixelMapping& map, const RemovedParticles& removed, int size,
                  std::vector<std::uint8_t>& layer) {
  const int arm = std::max(2, size);
  const auto marker = premultiplied(k_removed_colour, 1.0);
  for (std::size_t k = 0; k < removed.x.size(); ++k) {
    const int i = static_cast<int>(std::floor(map.column(removed.x[k])));
    const int j = static_cast<int>(std::floor(map.row(removed.y[k])));
    for (int d = -arm; d <= arm; ++d) {
      put(layer, map.width, map.height, i + d, j + d, marker);
      put(layer, map.width, map.height, i + d, j - d, marker);
    }
  }
}

}  // namespace

void ParticleLayer::draw_points(const PixelMapping& map, const ParticleView& p,
                                const ParticleStyle& style) {
  std::vector<std::uint8_t>& layer = rgba_;
  const int below = (style.point_size - 1) / 2, above = style.point_size / 2;
  for (std::size_t k = 0; k < p.count; ++k) {
    const int i = static_cast<int>(std::floor(map.column(p.position_x[k])));
    const int j = static_cast<int>(std::floor(map.row(p.position_y[k])));
    if (i + above < 0 || j + above < 0 || i - below >= map.width || j - below >= map.height) {
      continue;
    }
    const auto value =
        premultiplied(particle_colour(p, k, style), static_cast<float>(style.opacity));
    for (int dj = -below; dj <= above; ++dj) {
      for (int di = -below; di <= above; ++di)
        put(layer, map.width, map.height, i + di, j + dj, value);
    }
  }
}

void ParticleLayer::draw_splats(const PixelMapping& map, const ParticleView& p,
                                const ParticleStyle& style) {
  std::vector<std::uint8_t>& layer = rgba_;
  const bool by_region = style.colouring == ParticleColouring::region;
  // By region: each particle's volume into its region's channel. By field: volume and
  // volume x field.
  const int channels = by_region ? 3 : 2;
  amounts_.resize(p.count * (by_region ? 1 : 2));
  channel_.resize(by_region ? p.count : 0);
  const auto n = static_cast<std::ptrdiff_t>(p.count);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const double volume = p.mass[k] / p.density[k];
    if (by_region) {
      amounts_[k] = static_cast<float>(volume);
      channel_[k] = static_cast<std::uint8_t>(region_channel(p.region ? p.region[k] : 2));
    } else {
      amounts_[2 * k] = static_cast<float>(volume);
      amounts_[2 * k + 1] = static_cast<float>(volume * particle_value(style.field, p, k));
    }
  }
  const SplatLayers& splat =
      splatter_.splat(map, {p.count, p.position_x, p.position_y, p.smoothing_length, channels,
                            amounts_, by_region ? channel_.data() : nullptr});
  const std::size_t plane = static_cast<std::size_t>(map.width) * map.height;
  const float* first = splat.values.data();
  const auto pixels = static_cast<std::ptrdiff_t>(plane);
  const auto opacity = static_cast<float>(style.opacity);
  std::uint8_t* const out = layer.data();  // (the layer is not cleared: every pixel is written)
  if (by_region) {
    // The colour is the regions' mean weighed by their coverage. One pixel a vector lane, no
    // branch: an uncovered pixel (or NaN) gets weights and alpha 0, so bytes 0; a covered one
    // the float operations of premultiplied(), hence the same bytes as one pixel at a time.
    const float region_r[3] = {k_region_colour[0].r, k_region_colour[1].r, k_region_colour[2].r};
    const float region_g[3] = {k_region_colour[0].g, k_region_colour[1].g, k_region_colour[2].g};
    const float region_b[3] = {k_region_colour[0].b, k_region_colour[1].b, k_region_colour[2].b};
#pragma omp parallel for simd schedule(static)
    for (std::ptrdiff_t k = 0; k < pixels; ++k) {
      const float coverage = first[k] + (first[plane + k] + first[2 * plane + k]);
      const bool covered = coverage > 0.0f;
      const float divisor = covered ? coverage : 1.0f;
      float r = 0, g = 0, b = 0;
      for (int ch = 0; ch < 3; ++ch) {
        const float w = (covered ? first[ch * plane + k] : 0.0f) / divisor;
        r += w * region_r[ch];
        g += w * region_g[ch];
        b += w * region_b[ch];
      }
      const float alpha = opacity * std::min(1.0f, 2.0f * (covered ? coverage : 0.0f));
      // As premultiplied(): the byte colour, then times alpha.
      const float r8 = to_byte(std::min(r, 255.0f)), g8 = to_byte(std::min(g, 255.0f)),
                  b8 = to_byte(std::min(b, 255.0f));
      out[4 * k] = to_byte(r8 * alpha);
      out[4 * k + 1] = to_byte(g8 * alpha);
      out[4 * k + 2] = to_byte(b8 * alpha);
      out[4 * k + 3] = to_byte(255.0f * alpha);
    }
    return;
  }
  const ColourScaleMap& scale = style.scale;
  if (scale.scale == ColourScale::linear) {
    // The field's mean, through Colormap::at(scale.position(...)) as one pixel a vector lane,
    // without a branch (as the region colouring above): the same bytes.
    float table_r[Colormap::k_size], table_g[Colormap::k_size], table_b[Colormap::k_size];
    for (int i = 0; i < Colormap::k_size; ++i) {
      const Rgba c = style.colormap->table()[i];
      table_r[i] = c.r;
      table_g[i] = c.g;
      table_b[i] = c.b;
    }
    const double low = scale.low, span = scale.high - scale.low;
    constexpr auto top = static_cast<double>(Colormap::k_size - 1);
#pragma omp parallel for simd schedule(static)
    for (std::ptrdiff_t k = 0; k < pixels; ++k) {
      const float coverage = first[k];
      const bool covered = coverage > 0.0f;
      const float mean = (covered ? first[plane + k] : 0.0f) / (covered ? coverage : 1.0f);
      const double t = (static_cast<double>(mean) - low) / span;  // ColourScaleMap::position
      // Colormap::index: NaN and t <= 0 give entry 0, t >= 1 the last.
      const double entry = !(t > 0.0) ? 0.0 : t >= 1.0 ? top : t * top + 0.5;
      const int i = static_cast<int>(entry);
      const float alpha = opacity * std::min(1.0f, 2.0f * (covered ? coverage : 0.0f));
      out[4 * k] = to_byte(table_r[i] * alpha);
      out[4 * k + 1] = to_byte(table_g[i] * alpha);
      out[4 * k + 2] = to_byte(table_b[i] * alpha);
      out[4 * k + 3] = to_byte(255.0f * alpha);
    }
    return;
  }
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < pixels; ++k) {
    const float coverage = first[k];
    if (!(coverage > 0.0f)) {
      std::memset(out + static_cast<std::size_t>(k) * 4, 0, 4);
      continue;
    }
    const Rgba c = style.colormap->at(style.scale.position(first[plane + k] / coverage));
    const auto value = premultiplied(c, opacity * std::min(1.0f, 2.0f * coverage));
    std::memcpy(out + static_cast<std::size_t>(k) * 4, value.data(), 4);
  }
}

const std::vector<std::uint8_t>& ParticleLayer::draw(const PixelMapping& map,
                                                     const ParticleView& particles,
                                                     const ParticleStyle& style,
                                                     const RemovedParticles& removed) {
  rgba_.resize(static_cast<std::size_t>(map.width) * map.height * 4);
  // Splats write every pixel of the layer; points and no particles start from a clear one.
  if (style.colouring == ParticleColouring::none || style.mode == ParticleMode::points) {
    std::fill(rgba_.begin(), rgba_.end(), std::uint8_t{0});
  }
  if (style.colouring == ParticleColouring::none) return rgba_;
  if (style.mode == ParticleMode::points) {
    draw_points(map, particles, style);
  } else {
    draw_splats(map, particles, style);
  }
  if (style.colouring == ParticleColouring::region) {
    draw_removed(map, removed, style.point_size, rgba_);
  }
  return rgba_;
}

std::vector<std::uint8_t> particle_layer(const PixelMapping& map, const ParticleView& particles,
                                         const ParticleStyle& style,
                                         const RemovedParticles& removed) {
  ParticleLayer layer;
  return layer.draw(map, particles, style, removed);
}

}  // namespace blast::render
