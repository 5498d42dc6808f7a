// See ticks.hpp.
#include "render/ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace blast::render {
namespace {

/// The nice number (1, 2, 5 x 10^k) nearest to x (Heckbert's nicenum with rounding).
double nice_step(double x) {
  const double exponent = std::floor(std::log10(x));
  const double fraction = x / std::pow(10.0, exponent);
  const double nice = fraction < 1.5 ? 1.0 : fraction < 3.0 ? 2.0 : fraction < 7.0 ? 5.0 : 10.0;
  return nice * std::pow(10.0, exponent);
}

/// Removes a trailing exponent's "+" and leading zeros: "2.5e+13" -> "2.5e13", "1e-05" -> "1e-5".
std::string tidy_exponent(std::string text) {
  const auto e = text.find('e');
  if (e == std::string::npos) return text;
  std::string mantissa = text.substr(0, e);
  std::string exponent = text.substr(e + 1);
  bool negative = !exponent.empty() && exponent[0] == '-';
  if (!exponent.empty() && (exponent[0] == '+' || exponent[0] == '-')) exponent.erase(0, 1);
  exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
  return mantissa + "e" + (negative ? "-" : "") + exponent;
}

}  // namespace

std::string format_tick(double value, double spacing) {
  if (std::abs(value) < spacing * 1e-9) value = 0.0;  // -0 and round-off at zero
  const double magnitude = std::max(std::abs(value), spacing);
  const int digits_after = std::max(0, -static_cast<int>(std::floor(std::log10(spacing) + 1e-9)));
  char buffer[64];
  if (magnitude >= 1e-3 && magnitude < 1e5) {
    std::snprintf(buffer, sizeof buffer, "%.*f", digits_after, value);
    return buffer;
  }
  if (value == 0.0) return "0";
  const int exponent = static_cast<int>(std::floor(std::log10(magnitude)));
  const int mantissa_digits =
      std::max(0, exponent - static_cast<int>(std::floor(std::log10(spacing) + 1e-9)));
  std::snprintf(buffer, sizeof buffer, "%.*e", std::min(mantissa_digits, 6), value);
  return tidy_exponent(buffer);
}

std::string format_number(double value, int significant) {
  char buffer[64];
  const double magnitude = std::abs(value);
  if (value == 0.0 || (magnitude >= 1e-3 && magnitude < 1e5)) {
    std::snprintf(buffer, sizeof buffer, "%.*g", significant, value);
    return buffer;
  }
  std::snprintf(buffer, sizeof buffer, "%.*e", significant - 1, value);
  return tidy_exponent(buffer);
}

std::vector<Tick> linear_ticks(double low, double high, int target) {
  std::vector<Tick> ticks;
  if (!(high > low) || !std::isfinite(low) || !std::isfinite(high)) return ticks;
  const double step = nice_step((high - low) / std::max(target - 1, 1));
  const double first = std::ceil(low / step - 1e-9) * step;
  for (double v = first; v <= high + step * 1e-9; v += step) {
    ticks.push_back({v, format_tick(v, step)});
    if (ticks.size() > 100) break;
  }
  return ticks;
}

std::vector<Tick> log_ticks(double low, double high, int target) {
  std::vector<Tick> ticks;
  if (!(low > 0.0) || !(high > low)) return ticks;
  const double decades = std::log10(high / low);
  if (decades < 1.0) return linear_ticks(low, high, target);
  const int first = static_cast<int>(std::floor(std::log10(low)));
  const int last = static_cast<int>(std::ceil(std::log10(high)));
  // Every decade when there are few; every n-th when there are many.
  const int every = std::max(1, static_cast<int>(std::ceil(decades / std::max(target, 2))));
  const bool with_2_and_5 = decades < 2.5;
  // One style for the whole axis: plain numbers when every decade is between 0.001 and 10^4,
  // else m e k.
  const bool plain = first >= -3 && last <= 4;
  for (int k = first; k <= last; ++k) {
    const double decade = std::pow(10.0, k);
    for (double m : {1.0, 2.0, 5.0}) {
      if (m != 1.0 && !with_2_and_5) continue;
      if (m == 1.0 && (k - first) % every != 0) continue;
      const double v = m * decade;
      if (v < low * (1 - 1e-12) || v > high * (1 + 1e-12)) continue;
      ticks.push_back({v, plain ? format_tick(v, decade)
                                : std::to_string(static_cast<int>(m)) + "e" + std::to_string(k)});
    }
  }
  return ticks;
}

}  // namespace blast::render
