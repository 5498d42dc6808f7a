// The paper's start-up schedule (Myers et al. 2024, Eq. 25): dt <= dt_initial n^2 on step n
// while t < 18 us, then CFL; checked against values computed by hand, alone and inside
// TimeControl (with the CFL limit, an output time at 18 us, and what follows it).
#include <catch2/catch.hpp>

#include <fstream>
#include <memory>
#include <sstream>

#include "hybrid/hybrid_simulation.hpp"
#include "run/run_loop.hpp"
#include "run/time_control.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_parser.hpp"
#include "timestep/timestep_schedule.hpp"

using namespace blast;

namespace {

TimestepParams paper_1kt() {
  TimestepParams p;
  p.rule = TimestepRule::paper;
  p.dt_initial = 6.25e-11;  // the paper's 1 kt value
  p.schedule_end = 18e-6;
  return p;
}

}  // namespace

TEST_CASE("Eq. 25: the cap is dt_initial n^2 for step n = 1, 2, ... until schedule_end",
          "[timestep]") {
  const TimestepParams p = paper_1kt();
  // step counts the steps already taken: the first step (n = 1) is dt_initial itself.
  CHECK(scheduled_dt_cap(p, 0.0, 0) == 6.25e-11);
  CHECK(scheduled_dt_cap(p, 6.25e-11, 1) == 2.5e-10);   // 4 dt_initial
  CHECK(*scheduled_dt_cap(p, 3.125e-10, 2) == Approx(5.625e-10).epsilon(1e-15));  // 9 dt_initial
  CHECK(*scheduled_dt_cap(p, 1e-6, 9) == Approx(6.25e-9).epsilon(1e-15));      // n = 10
  CHECK(*scheduled_dt_cap(p, 17e-6, 93) == Approx(5.5225e-7).epsilon(1e-15));  // n = 94
  // The cap is for steps that start before 18 us.
  CHECK(scheduled_dt_cap(p, 17.999e-6, 200));
  CHECK_FALSE(scheduled_dt_cap(p, 18e-6, 95));
  CHECK_FALSE(scheduled_dt_cap(p, 1e-3, 95));
  // Plain CFL has no cap at all.
  CHECK_FALSE(scheduled_dt_cap(TimestepParams{}, 0.0, 0));
}

TEST_CASE("TimeControl with the paper's schedule: n^2 steps, CFL, landing on 18 us, then growth",
          "[timestep][run]") {
  TimeControls time;
  time.end_time = 1e-3;
  OutputControls output;
  output.times = {18e-6};
  // first_step_factor 0.01 and growth 2 would give other steps: the schedule replaces them.
  TimeControl control(time, 0.01, 2.0, OutputSchedule(output, time.end_time), paper_1kt());

  // The CFL step is smaller than the cap: CFL wins (Eq. 25 is a maximum).
  StepChoice cfl = control.next(0.0, 0, 1e-11);
  CHECK(cfl.dt == 1e-11);
  CHECK(cfl.limit == StepLimit::stable);

  // With a large CFL step the steps are 6.25e-11 n^2. After 94 of them the time is
  // 6.25e-11 * 94 * 95 * 189 / 6 = 6.25e-11 * 281295 = 1.75809375e-5 s; step 95 would end at
  // 6.25e-11 * 290320 = 1.8145e-5 s, past the output at 18 us, so it is clipped onto it.
  double t = 0.0;
  long step = 0;
  for (; step < 94; ++step) {
    const StepChoice c = control.next(t, step, 1.0);
    const double n = static_cast<double>(step + 1);
    REQUIRE(c.dt == 6.25e-11 * n * n);
    REQUIRE(c.limit == StepLimit::schedule);
    REQUIRE_FALSE(c.lands_on_output);
    control.taken(c);
    t += c.dt;
  }
  CHECK(t == Approx(1.75809375e-5).epsilon(1e-13));
  const StepChoice clipped = control.next(t, step, 1.0);
  CHECK(clipped.lands_on_output);
  CHECK(clipped.limit == StepLimit::output_time);
  CHECK(clipped.dt == Approx(18e-6 - 1.75809375e-5).epsilon(1e-9));
  control.taken(clipped);
  ++step;
  t = control.schedule().next_after(t);
  REQUIRE(t == 18e-6);

  // From 18 us on: the CFL step, with the usual growth cap from the last full scheduled step
  // (5.5225e-7 s), so the step does not jump from the cap to the CFL step at once.
  const StepChoice after = control.next(t, step, 1.0);
  CHECK(after.limit == StepLimit::growth);
  CHECK(after.dt == Approx(2.0 * 5.5225e-7).epsilon(1e-15));
  control.taken(after);
  const StepChoice cfl_after = control.next(t + after.dt, step + 1, 1e-6);
  CHECK(cfl_after.limit == StepLimit::stable);
  CHECK(cfl_after.dt == 1e-6);
}

TEST_CASE("the 10 kt schedule starts at 3.125e-11 s", "[timestep]") {
  TimestepParams p = paper_1kt();
  p.dt_initial = 3.125e-11;
  TimeControls time;
  time.end_time = 1e-3;
  TimeControl control(time, 0.01, 2.0, OutputSchedule(OutputControls{}, 1e-3), p);
  CHECK(control.next(0.0, 0, 1.0).dt == 3.125e-11);
  CHECK(control.next(3.125e-11, 1, 1.0).dt == 1.25e-10);
}

TEST_CASE("[timestep] in a scene: keys, defaults and errors naming file, line and key",
          "[timestep][scene]") {
  const std::string head =
      "[scene]\nname = \"t\"\n[domain]\nx = [0.0, 1.0]\ny = [0.0, 1.0]\ncell_size = 0.125\n"
      "[ambient]\ndensity = 1.0\npressure = 1.0\n[time]\nend = 1e-3\n";
  SECTION("plain CFL is the default") {
    const Scene s = parse_scene(head, "t.toml");
    CHECK(s.timestep.rule == TimestepRule::cfl);
  }
  SECTION("the paper's schedule, schedule_end defaults to 18 us") {
    const Scene s =
        parse_scene(head + "[timestep]\nschedule = \"paper\"\ndt_initial = 6.25e-11\n", "t.toml");
    CHECK(s.timestep.rule == TimestepRule::paper);
    CHECK(s.timestep.dt_initial == 6.25e-11);
    CHECK(s.timestep.schedule_end == 1.8e-5);
    // The resolved scene reads back as the same scene.
    CHECK(parse_scene(resolved_scene_toml(s), "r.toml").timestep == s.timestep);
  }
  auto parse_error = [](const std::string& text, const std::string& tail) {
    try {
      parse_scene(text + tail, "t.toml");
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto error_of = [&](const std::string& tail) {
    try {
      parse_scene(head + tail, "t.toml");
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error_of("[timestep]\nschedule = \"paper\"\n"),
             Catch::Contains("t.toml:12: [timestep] schedule = \"paper\" needs dt_initial"));
  CHECK_THAT(error_of("[timestep]\nschedule = \"paper\"\ndt_initial = -1.0\n"),
             Catch::Contains("t.toml:14: [timestep] dt_initial = -1 must be > 0"));
  CHECK_THAT(error_of("[timestep]\nschedule = \"paper\"\ndt_initial = 1e-4\nschedule_end = 1e-5\n"),
             Catch::Contains("t.toml:14: [timestep] dt_initial = 1e-04 must be < schedule_end"));
  CHECK_THAT(error_of("[timestep]\ndt_initial = 1e-10\n"),
             Catch::Contains("t.toml:13: [timestep] dt_initial applies only to schedule = \"paper\""));
  CHECK_THAT(error_of("[timestep]\nschedule = \"papr\"\n"),
             Catch::Contains("t.toml:13: [timestep] schedule = \"papr\" must be one of: cfl, paper"));
  CHECK_THAT(error_of("[timestep]\nschedule = \"paper\"\ndt_initial = 1e-10\n").substr(0, 8),
             Catch::Equals("no error"));
  // fixed_dt in [time] (line 12 with this head) and the schedule cannot both set the step.
  CHECK_THAT(parse_error(head, "fixed_dt = 1e-6\n[timestep]\nschedule = \"paper\"\ndt_initial = 1e-10\n"),
             Catch::Contains("t.toml:14: [timestep] schedule = \"paper\" and [time] fixed_dt"));
}

namespace {

/// Records the step and its limit at every step.
class StepRecorder final : public Observer {
 public:
  explicit StepRecorder(std::vector<std::pair<double, StepLimit>>& steps) : steps_(steps) {}
  std::string name() const override { return "steps"; }
  void on_step(const RunView& v) override { steps_.emplace_back(v.dt, v.limit); }

 private:
  std::vector<std::pair<double, StepLimit>>& steps_;
};

}  // namespace

TEST_CASE("the hybrid's FVM step follows the schedule (SPH sub-cycles inside it)",
          "[timestep][hybrid]") {
  // The paper's own dimensionless hybrid blast without its fixed step, on Eq. 25 from 1e-5:
  // the coarse CFL step is ~8e-4, so the first steps are the schedule's.
  std::ifstream file(std::string(BLAST_SOURCE_DIR) + "/scenes/seed-blast.toml");
  std::stringstream text;
  text << file.rdbuf();
  std::string scene_text = text.str();
  const std::string fixed = "fixed_dt = 1e-3";
  REQUIRE(scene_text.find(fixed) != std::string::npos);
  scene_text.replace(scene_text.find(fixed), fixed.size(), "max_steps = 4");
  scene_text += "\n[timestep]\nschedule = \"paper\"\ndt_initial = 1e-5\nschedule_end = 1e-3\n";
  const Scene scene = parse_scene(scene_text, "seed-blast-eq25.toml");
  HybridSimulation simulation(scene);
  std::vector<std::pair<double, StepLimit>> steps;
  std::vector<std::unique_ptr<Observer>> observers;
  observers.push_back(std::make_unique<StepRecorder>(steps));
  const RunSummary summary = run_simulation(scene, simulation, observers);
  INFO(summary.outcome.failure);
  REQUIRE(summary.steps == 4);
  REQUIRE(steps.size() == 4);
  for (std::size_t k = 0; k < 4; ++k) {
    const double n = static_cast<double>(k + 1);
    CHECK(steps[k].first == Approx(1e-5 * n * n).epsilon(1e-15));
    CHECK(steps[k].second == StepLimit::schedule);
  }
  CHECK(simulation.hybrid_counters().sub_steps >= 4);  // the particles took at least one step each
}
