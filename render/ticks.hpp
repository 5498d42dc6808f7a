// Axis ticks at "nice" values (1, 2, 5 x 10^k; Heckbert, "Nice numbers for graph labels",
// Graphics Gems, 1990) for linear axes, and at decades (with 2 and 5 when the range is short)
// for log axes, with labels that print just the digits the spacing needs.
#pragma once

#include <string>
#include <vector>

namespace blast::render {

struct Tick {
  double value = 0.0;
  std::string label;
};

/// About `target` ticks inside [low, high] (low < high).
[[nodiscard]] std::vector<Tick> linear_ticks(double low, double high, int target = 5);

/// Ticks inside [low, high] for a log axis (0 < low < high).
[[nodiscard]] std::vector<Tick> log_ticks(double low, double high, int target = 5);

/// `value` with enough digits to tell apart values `spacing` apart: "0.25", "1500", "2.5e13".
[[nodiscard]] std::string format_tick(double value, double spacing);

/// A compact number for titles and legends with `significant` digits: "1.234e-04", "0.5".
[[nodiscard]] std::string format_number(double value, int significant = 4);

}  // namespace blast::render
