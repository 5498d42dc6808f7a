// Output schedules and time-step control: first step, growth cap, landing on output times.
#include <catch2/catch.hpp>

#include "run/time_control.hpp"

using namespace blast;

TEST_CASE("output schedule merges the interval, the listed times and the end", "[run]") {
  OutputControls output;
  output.interval = 0.25;
  output.times = {0.1, 0.5, 2.0};  // 2.0 is past the end and is dropped; 0.5 is also on the grid
  const OutputSchedule schedule(output, 1.0);
  REQUIRE(schedule.times() == std::vector<double>{0.1, 0.25, 0.5, 0.75, 1.0});
  CHECK(schedule.next_after(0.0) == 0.1);
  CHECK(schedule.next_after(0.1) == 0.25);
  CHECK(schedule.next_after(0.3) == 0.5);
  CHECK(schedule.next_after(1.0) == 1.0);
}

TEST_CASE("an interval that does not divide the end time still ends on the end", "[run]") {
  OutputControls output;
  output.interval = 0.3;
  const OutputSchedule schedule(output, 1.0);
  REQUIRE(schedule.times().size() == 4);
  CHECK(schedule.times()[2] == Approx(0.9));
  CHECK(schedule.times().back() == 1.0);
}

TEST_CASE("time control: first-step factor, growth cap, clipping to outputs", "[run]") {
  TimeControls time;
  time.end_time = 1.0;
  OutputControls output;
  output.times = {0.5};
  TimeControl control(time, 0.01, 2.0, OutputSchedule(output, 1.0));

  StepChoice first = control.next(0.0, 0, 0.1);
  CHECK(first.dt == Approx(0.001));
  CHECK(first.limit == StepLimit::first_step);
  control.taken(first);

  StepChoice second = control.next(0.001, 1, 0.1);
  CHECK(second.dt == Approx(0.002));  // may at most double
  CHECK(second.limit == StepLimit::growth);
  control.taken(second);

  StepChoice stable = control.next(0.003, 2, 0.003);
  CHECK(stable.dt == 0.003);
  CHECK(stable.limit == StepLimit::stable);
  control.taken(stable);

  // A step that would overshoot the output at 0.5 lands on it.
  StepChoice clipped = control.next(0.499, 3, 0.004);
  CHECK(clipped.dt == Approx(0.001));
  CHECK(clipped.lands_on_output);
  CHECK(clipped.limit == StepLimit::output_time);
  control.taken(clipped);
  // ... and the short step does not throttle the growth of the next one.
  StepChoice after = control.next(0.5, 4, 0.005);
  CHECK(after.dt == 0.005);

  StepChoice last = control.next(0.998, 5, 0.005);
  CHECK(last.dt == Approx(0.002));
  CHECK(last.limit == StepLimit::end_time);
}

TEST_CASE("a fixed time step is used as given, still landing on outputs", "[run]") {
  TimeControls time;
  time.end_time = 0.01;
  time.fixed_dt = 0.003;
  TimeControl control(time, 0.01, 2.0, OutputSchedule(OutputControls{}, 0.01));
  StepChoice s = control.next(0.0, 0, 1.0);
  CHECK(s.dt == 0.003);
  CHECK(s.limit == StepLimit::fixed);
  s = control.next(0.009, 3, 1.0);
  CHECK(s.dt == Approx(0.001));
  CHECK(s.lands_on_output);
}

TEST_CASE("listed output times are told apart from the regular interval", "[run]") {
  OutputControls output;
  output.interval = 100e-6;
  output.times = {18e-6, 100e-6, 225e-6, 631e-6};
  const OutputSchedule schedule(output, 1e-3);
  REQUIRE(schedule.times().size() == 13);  // 10 multiples of 100 us, plus 18, 225 and 631 us
  CHECK(schedule.listed(18e-6));
  CHECK(schedule.listed(100e-6));  // listed and on the interval
  CHECK(schedule.listed(225e-6));
  CHECK(schedule.listed(631e-6));
  CHECK(schedule.listed(1e-3));  // the end
  CHECK_FALSE(schedule.listed(200e-6));
  CHECK_FALSE(schedule.listed(0.0));
}
