// The arithmetic of a method comparison, apart from files and plots: curves sampled at a time by
// linear interpolation (wall time against simulated time from probes.csv), speed-ups as ratios of
// wall times at equal simulated time (paper Fig. 7), and signed relative errors.
#pragma once

#include <vector>

namespace blast {

/// A curve against simulated time, times ascending.
struct TimeSeries {
  std::vector<double> time, value;
  [[nodiscard]] bool empty() const { return time.empty(); }
};

/// The value at `t`, linear between the neighbouring samples; the exact sample where `t` is
/// one; NaN outside [first, last] time (beyond a relative tolerance of 1e-9) or when empty.
[[nodiscard]] double value_at(const TimeSeries& series, double t);

/// Wall time of `slow` over wall time of `fast` at simulated time t (how many times faster
/// `fast` is); NaN where either is not known or `fast`'s wall time is not positive.
[[nodiscard]] double speed_up(const TimeSeries& slow_wall, const TimeSeries& fast_wall, double t);

/// (value - reference) / reference; NaN if the reference is not positive or either is NaN.
[[nodiscard]] double relative_error(double value, double reference);

/// `samples` times evenly spaced over (0, end], merged with `times` (sorted, duplicates within
/// 1e-9 relative removed).
[[nodiscard]] std::vector<double> sample_times(double end, int samples,
                                               const std::vector<double>& times);

}  // namespace blast
