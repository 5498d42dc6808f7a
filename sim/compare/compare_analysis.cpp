// See compare_analysis.hpp.
#include "compare/compare_analysis.hpp"

#include <algorithm>
#include <cmath>

namespace blast {
namespace {

bool close(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

}  // namespace

double value_at(const TimeSeries& s, double t) {
  if (s.empty()) return NAN;
  if (close(t, s.time.front())) return s.value.front();
  if (close(t, s.time.back())) return s.value.back();
  if (t < s.time.front() || t > s.time.back()) return NAN;
  const std::size_t k = static_cast<std::size_t>(
      std::upper_bound(s.time.begin(), s.time.end(), t) - s.time.begin());
  // s.time[k - 1] <= t < s.time[k]; an exact sample is taken as it is.
  if (close(t, s.time[k - 1])) return s.value[k - 1];
  if (close(t, s.time[k])) return s.value[k];
  const double w = (t - s.time[k - 1]) / (s.time[k] - s.time[k - 1]);
  return (1.0 - w) * s.value[k - 1] + w * s.value[k];
}

double speed_up(const TimeSeries& slow_wall, const TimeSeries& fast_wall, double t) {
  const double slow = value_at(slow_wall, t), fast = value_at(fast_wall, t);
  if (!std::isfinite(slow) || !std::isfinite(fast) || !(fast > 0.0)) return NAN;
  return slow / fast;
}

double relative_error(double value, double reference) {
  if (!std::isfinite(value) || !(reference > 0.0)) return NAN;
  return (value - reference) / reference;
}

std::vector<double> sample_times(double end, int samples, const std::vector<double>& times) {
  std::vector<double> out(times);
  for (int k = 1; k <= samples; ++k) out.push_back(end * k / samples);
  std::sort(out.begin(), out.end());
  std::vector<double> unique;
  for (double t : out) {
    if (unique.empty() || !close(t, unique.back())) unique.push_back(t);
  }
  return unique;
}

}  // namespace blast
