// The sampled matplotlib colour tables (internal to colormap.cpp and its test).
#pragma once

#include <array>

namespace blast::render::colormap_tables {

struct Srgb {
  double r, g, b;
};

/// Entries 0, 5, 10, ..., 255 of the 256-entry tables: linear interpolation between them
/// reproduces the full tables to within 0.72 / 255 per channel (checked against the full tables
/// when these samples were taken).
inline constexpr int k_samples = 52;
inline constexpr int k_sample_step = 5;

extern const std::array<Srgb, k_samples> k_viridis;
extern const std::array<Srgb, k_samples> k_inferno;
extern const std::array<Srgb, k_samples> k_magma;

}  // namespace blast::render::colormap_tables
