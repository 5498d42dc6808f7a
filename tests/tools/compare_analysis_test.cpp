// The arithmetic of `blast compare`: curves sampled by linear interpolation, speed-ups as
// ratios of wall times at equal simulated time, signed relative errors, the sample times.
#include <catch2/catch.hpp>

#include <cmath>

#include "compare/compare_analysis.hpp"

using namespace blast;

TEST_CASE("value_at takes exact samples, interpolates between them and is NaN outside",
          "[compare]") {
  const TimeSeries s{{0.0, 1.0, 3.0}, {0.0, 10.0, 30.0}};
  CHECK(value_at(s, 1.0) == 10.0);
  CHECK(value_at(s, 2.0) == Approx(20.0));
  CHECK(value_at(s, 3.0) == 30.0);
  CHECK(std::isnan(value_at(s, 3.1)));
  CHECK(std::isnan(value_at(TimeSeries{}, 1.0)));
}

TEST_CASE("speed_up is the ratio of wall times at the same simulated time", "[compare]") {
  const TimeSeries slow{{0.0, 1.0, 2.0}, {0.0, 40.0, 100.0}};
  const TimeSeries fast{{0.0, 0.5, 2.0}, {0.0, 1.0, 4.0}};
  CHECK(speed_up(slow, fast, 2.0) == Approx(25.0));
  CHECK(speed_up(slow, fast, 1.0) == Approx(40.0 / 2.0));
  CHECK(std::isnan(speed_up(slow, fast, 0.0)));  // no wall time yet
}

TEST_CASE("relative errors and sample times", "[compare]") {
  CHECK(relative_error(1.1, 1.0) == Approx(0.1));
  CHECK(relative_error(0.9, 1.0) == Approx(-0.1));
  CHECK(std::isnan(relative_error(1.0, 0.0)));
  const auto t = sample_times(1.0, 4, {0.5, 0.6});
  CHECK(t == std::vector<double>{0.25, 0.5, 0.6, 0.75, 1.0});
}
