// See colormap.hpp. The cool-warm map is computed, not tabulated: Moreland's interpolation in
// his Msh space (polar CIELAB) between blue (59, 76, 192) and red (180, 4, 38) through a white
// of M = 88 (Moreland 2009, sec. 5 and the appendix), with sRGB and CIELAB for a D65 white.
#include "render/colormap.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/colormap_tables.hpp"

namespace blast::render {
namespace {

using colormap_tables::Srgb;

std::uint8_t to_byte(double v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

Rgba to_rgba(const Srgb& c) {
  return {to_byte(c.r), to_byte(c.g), to_byte(c.b), 255};
}

Srgb sampled(const std::array<Srgb, colormap_tables::k_samples>& samples, int entry) {
  const int step = colormap_tables::k_sample_step;
  const int k = std::min(entry / step, colormap_tables::k_samples - 2);
  const double f = static_cast<double>(entry - k * step) / step;
  const Srgb& a = samples[k];
  const Srgb& b = samples[k + 1];
  return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f};
}

// --- sRGB <-> CIELAB (D65), for the cool-warm map --------------------------------------------
constexpr double k_white[3] = {0.95047, 1.0, 1.08883};

double to_linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
double to_gamma(double c) {
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}
double lab_f(double t) {
  constexpr double d = 6.0 / 29.0;
  return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
}
double lab_f_inverse(double t) {
  constexpr double d = 6.0 / 29.0;
  return t > d ? t * t * t : 3 * d * d * (t - 4.0 / 29.0);
}

struct Lab {
  double l, a, b;
};

Lab to_lab(const Srgb& c) {
  const double r = to_linear(c.r), g = to_linear(c.g), b = to_linear(c.b);
  const double x = 0.4124 * r + 0.3576 * g + 0.1805 * b;
  const double y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  const double z = 0.0193 * r + 0.1192 * g + 0.9505 * b;
  const double fx = lab_f(x / k_white[0]), fy = lab_f(y / k_white[1]), fz = lab_f(z / k_white[2]);
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

Srgb from_lab(const Lab& lab) {
  const double fy = (lab.l + 16) / 116, fx = fy + lab.a / 500, fz = fy - lab.b / 200;
  const double x = k_white[0] * lab_f_inverse(fx), y = k_white[1] * lab_f_inverse(fy),
               z = k_white[2] * lab_f_inverse(fz);
  const double r = 3.2406 * x - 1.5372 * y - 0.4986 * z;
  const double g = -0.9689 * x + 1.8758 * y + 0.0415 * z;
  const double b = 0.0557 * x - 0.2040 * y + 1.0570 * z;
  return {to_gamma(std::max(r, 0.0)), to_gamma(std::max(g, 0.0)), to_gamma(std::max(b, 0.0))};
}

struct Msh {
  double m, s, h;
};

Msh to_msh(const Srgb& c) {
  const Lab lab = to_lab(c);
  const double m = std::sqrt(lab.l * lab.l + lab.a * lab.a + lab.b * lab.b);
  return {m, std::acos(lab.l / m), std::atan2(lab.b, lab.a)};
}

/// Moreland's hue spin when interpolating from a saturated to an unsaturated colour.
double adjust_hue(const Msh& saturated, double unsaturated_m) {
  if (saturated.m >= unsaturated_m) return saturated.h;
  const double spin = saturated.s *
                      std::sqrt(unsaturated_m * unsaturated_m - saturated.m * saturated.m) /
                      (saturated.m * std::sin(saturated.s));
  return saturated.h > -std::numbers::pi / 3 ? saturated.h + spin : saturated.h - spin;
}

Srgb cool_warm(double t) {
  Msh c1 = to_msh({59 / 255.0, 76 / 255.0, 192 / 255.0});
  Msh c2 = to_msh({180 / 255.0, 4 / 255.0, 38 / 255.0});
  // 1. Both ends saturated and far apart in hue: pass through an unsaturated white.
  if (c1.s > 0.05 && c2.s > 0.05 && std::abs(c1.h - c2.h) > std::numbers::pi / 3) {
    const double white_m = std::max({c1.m, c2.m, 88.0});
    if (t < 0.5) {
      c2 = {white_m, 0.0, 0.0};
      t = 2 * t;
    } else {
      c1 = {white_m, 0.0, 0.0};
      t = 2 * t - 1;
    }
  }
  // 2. Spin the hue of the unsaturated end.
  if (c1.s < 0.05 && c2.s > 0.05) {
    c1.h = adjust_hue(c2, c1.m);
  } else if (c2.s < 0.05 && c1.s > 0.05) {
    c2.h = adjust_hue(c1, c2.m);
  }
  // 3. Linear interpolation in Msh.
  const Msh c{(1 - t) * c1.m + t * c2.m, (1 - t) * c1.s + t * c2.s, (1 - t) * c1.h + t * c2.h};
  return from_lab({c.m * std::cos(c.s), c.m * std::sin(c.s) * std::cos(c.h),
                   c.m * std::sin(c.s) * std::sin(c.h)});
}

Srgb entry_colour(ColormapName name, int entry) {
  const double t = entry / static_cast<double>(Colormap::k_size - 1);
  switch (name) {
    case ColormapName::viridis:
      return sampled(colormap_tables::k_viridis, entry);
    case ColormapName::inferno:
      return sampled(colormap_tables::k_inferno, entry);
    case ColormapName::magma:
      return sampled(colormap_tables::k_magma, entry);
    case ColormapName::coolwarm:
      return cool_warm(t);
    case ColormapName::grey:
      return {t, t, t};
  }
  return {t, t, t};
}

}  // namespace

Colormap::Colormap(ColormapName name, bool reversed) : name_(name) {
  for (int k = 0; k < k_size; ++k) {
    table_[reversed ? k_size - 1 - k : k] = to_rgba(entry_colour(name, k));
  }
}

std::string_view colormap_name(ColormapName name) {
  switch (name) {
    case ColormapName::viridis:
      return "viridis";
    case ColormapName::inferno:
      return "inferno";
    case ColormapName::magma:
      return "magma";
    case ColormapName::coolwarm:
      return "coolwarm";
    case ColormapName::grey:
      return "grey";
  }
  return "?";
}

double lightness(Rgba colour) {
  return to_lab({colour.r / 255.0, colour.g / 255.0, colour.b / 255.0}).l;
}

}  // namespace blast::render
