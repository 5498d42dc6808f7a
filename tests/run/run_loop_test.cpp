// The run loop: observers called at the right moments; a non-physical state stops the run with
// where and when, and every observer still finishes.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <memory>

#include "run/fvm_simulation.hpp"
#include "run/run_loop.hpp"

using namespace blast;

namespace {

/// A stand-in method: stable step 0.1, goes bad after `bad_after` steps.
class FakeSimulation final : public Simulation {
 public:
  explicit FakeSimulation(long bad_after, double stable = 0.1)
      : bad_after_(bad_after), stable_(stable) {}
  std::string method_name() const override { return "fake"; }
  const IdealGas& gas() const override { return gas_; }
  double stable_time_step() override { return stable_; }
  void advance(double) override { ++steps_; }
  std::optional<std::string> health_problem() const override {
    if (steps_ >= bad_after_) return std::string("particle 7 at (0.5, 0.25): density nan");
    return std::nullopt;
  }
  Totals totals() const override { return {}; }
  std::optional<GridView> grid() const override { return std::nullopt; }
  std::vector<PlanItem> plan() const override { return {}; }
  std::vector<std::pair<std::string, double>> counters() const override { return {}; }

 private:
  IdealGas gas_;
  long bad_after_;
  double stable_;
  long steps_ = 0;
};

struct Counts {
  int starts = 0, steps = 0, outputs = 0, finishes = 0;
  std::vector<double> output_times;
  RunOutcome outcome;
};

class CountingObserver final : public Observer {
 public:
  explicit CountingObserver(Counts& counts) : counts_(counts) {}
  std::string name() const override { return "counting"; }
  void on_start(const RunView&) override { ++counts_.starts; }
  void on_step(const RunView&) override { ++counts_.steps; }
  void on_output(const RunView& v) override {
    ++counts_.outputs;
    counts_.output_times.push_back(v.time);
  }
  void on_finish(const RunView&, const RunOutcome& o) override {
    ++counts_.finishes;
    counts_.outcome = o;
  }

 private:
  Counts& counts_;
};

Scene fake_scene() {
  Scene s;
  s.name = "fake";
  s.time.end_time = 1.0;
  s.output.interval = 0.2;
  s.fvm.first_step_factor = 1.0;
  return s;
}

}  // namespace

TEST_CASE("observers see the start, every step, every output and the finish", "[run]") {
  const Scene scene = fake_scene();
  FakeSimulation simulation(1000);
  Counts counts;
  std::vector<std::unique_ptr<Observer>> observers;
  observers.push_back(std::make_unique<CountingObserver>(counts));
  const RunSummary summary = run_simulation(scene, simulation, observers);
  CHECK(summary.outcome.completed);
  CHECK(summary.time == 1.0);
  CHECK(summary.steps == 10);
  CHECK(counts.starts == 1);
  CHECK(counts.steps == 10);
  CHECK(counts.finishes == 1);
  // The start (t = 0) and every 0.2, each exactly (k * interval, not a sum of steps).
  REQUIRE(counts.output_times == std::vector<double>{0.0, 0.2, 0.4, 0.6000000000000001, 0.8, 1.0});
}

TEST_CASE("a non-physical state stops the run, naming where, the step and the time", "[run]") {
  const Scene scene = fake_scene();
  FakeSimulation simulation(3);
  Counts counts;
  std::vector<std::unique_ptr<Observer>> observers;
  observers.push_back(std::make_unique<CountingObserver>(counts));
  const RunSummary summary = run_simulation(scene, simulation, observers);
  CHECK_FALSE(summary.outcome.completed);
  CHECK(summary.steps == 3);
  CHECK_THAT(summary.outcome.failure, Catch::Contains("after step 3") &&
                                          Catch::Contains("time 0.3") &&
                                          Catch::Contains("particle 7 at (0.5, 0.25)"));
  CHECK(counts.finishes == 1);
  CHECK(counts.outcome.failure == summary.outcome.failure);
}

TEST_CASE("the FVM health check finds a NaN or negative-pressure cell", "[run][fvm]") {
  Scene scene;
  scene.name = "health";
  scene.domain.cell_size = 1.0 / 16;
  scene.time.end_time = 1.0;
  FvmSimulation simulation(scene);
  CHECK_FALSE(simulation.health_problem());
  ConservedFields& u = simulation.solver().conserved();
  const GridGeometry& g = simulation.solver().geometry();
  u.energy[g.index(5, 9)] = -1.0;  // negative pressure
  u.density[g.index(2, 11)] = std::numeric_limits<double>::quiet_NaN();
  const auto problem = simulation.health_problem();
  REQUIRE(problem);
  // The first bad cell in row order is (5, 9): rows are scanned from j = 0 upward.
  CHECK_THAT(*problem, Catch::Contains("cell (5, 9)") && Catch::Contains("2 bad cells"));
}

TEST_CASE("outputs land exactly on the paper's lineout times, with its step schedule", "[run]") {
  // 1 kt: Eq. 25 from 6.25e-11 s, a CFL step of 7e-6 s that divides none of the times, and
  // the lineout times of the paper's Figs. 8 and 13 besides an interval of 300 us.
  Scene scene;
  scene.name = "lineout-times";
  scene.time.end_time = 1e-3;
  scene.output.interval = 300e-6;
  scene.output.times = {18e-6, 100e-6, 225e-6, 631e-6, 1e-3};
  scene.timestep.rule = TimestepRule::paper;
  scene.timestep.dt_initial = 6.25e-11;
  FakeSimulation simulation(1000000, 7e-6);
  Counts counts;
  std::vector<std::unique_ptr<Observer>> observers;
  observers.push_back(std::make_unique<CountingObserver>(counts));
  const RunSummary summary = run_simulation(scene, simulation, observers);
  REQUIRE(summary.outcome.completed);
  // Exactly these doubles: the loop sets the time to the output time when a step lands on it.
  CHECK(counts.output_times ==
        std::vector<double>{0.0, 18e-6, 100e-6, 225e-6, 300e-6, 2 * 300e-6, 631e-6, 3 * 300e-6,
                            1e-3});
}
