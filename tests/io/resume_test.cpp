// A run interrupted and resumed from its newest state ends in a state bit-identical to an
// uninterrupted run's (FVM), whether it stopped at an output time or between outputs.
#include <catch2/catch.hpp>

#include "io/state_directory.hpp"
#include "io/state_reader.hpp"
#include "io_test_util.hpp"

using namespace blast;
using namespace blast::test;

namespace {

/// Asks the run to stop at the n-th scheduled output (not counting the initial one).
class StopAtOutput final : public Observer {
 public:
  explicit StopAtOutput(int n) : n_(n) {}
  std::string name() const override { return "stop-at-output"; }
  void on_output(const RunView& view) override {
    if (view.step > 0 && ++seen_ == n_) request_stop();
  }

 private:
  int n_, seen_ = 0;
};

/// Asks the run to stop after step n (between outputs).
class StopAfterStep final : public Observer {
 public:
  explicit StopAfterStep(long n) : n_(n) {}
  std::string name() const override { return "stop-after-step"; }
  void on_step(const RunView& view) override {
    if (view.step == n_) request_stop();
  }

 private:
  long n_;
};

/// Runs the scene from its newest state in `dir` to the end.
RunSummary resume(const Scene& scene, const fs::path& dir) {
  const NewestState newest = find_newest_state(dir);
  FvmSimulation simulation(scene);
  simulation.restore(newest.state.snapshot);
  const StateSnapshot& s = newest.state.snapshot;
  return run_with_states(scene, simulation, dir, {},
                         RunStart{s.time, s.step, s.growth_reference_dt});
}

/// Every state of `a` is in `b`, bit-identical, and both end in the same final state.
void require_same_states(const fs::path& a, const fs::path& b) {
  const auto files_a = list_state_files(a), files_b = list_state_files(b);
  REQUIRE(!files_a.empty());
  REQUIRE(files_a.back().step == files_b.back().step);
  for (const StateFileEntry& f : files_a) {
    INFO("state " << f.path.filename());
    REQUIRE(fs::exists(b / f.path.filename()));
    const LoadedState x = read_state_file(f.path), y = read_state_file(b / f.path.filename());
    require_identical(x.snapshot, y.snapshot);
    CHECK(x.metadata.scene_text == y.metadata.scene_text);
  }
}

}  // namespace

TEST_CASE("a run stopped at its second output and resumed ends bit-identical", "[io]") {
  const Scene scene = blast_scene();
  const fs::path whole = fresh_directory("resume-whole"), parts = fresh_directory("resume-output");
  FvmSimulation uninterrupted(scene);
  const RunSummary reference = run_with_states(scene, uninterrupted, whole);
  REQUIRE(reference.outcome.completed);

  FvmSimulation first(scene);
  std::vector<std::unique_ptr<Observer>> stop;
  stop.push_back(std::make_unique<StopAtOutput>(2));
  const RunSummary stopped = run_with_states(scene, first, parts, std::move(stop));
  REQUIRE(stopped.outcome.interrupted);
  CHECK(stopped.time == 0.02);
  CHECK(list_state_files(parts).size() == 3);  // 0, 0.01, 0.02

  const RunSummary resumed = resume(scene, parts);
  REQUIRE(resumed.outcome.completed);
  CHECK(resumed.steps == reference.steps);
  require_same_states(whole, parts);
  // Both series list the same states in the same way.
  std::ifstream xa(whole / "states.xdmf"), xb(parts / "states.xdmf");
  CHECK(std::string(std::istreambuf_iterator<char>(xa), {}) ==
        std::string(std::istreambuf_iterator<char>(xb), {}));
}

TEST_CASE("a run stopped between outputs and resumed ends bit-identical", "[io]") {
  const Scene scene = blast_scene();
  const fs::path whole = fresh_directory("resume-whole-2"), parts = fresh_directory("resume-step");
  FvmSimulation uninterrupted(scene);
  REQUIRE(run_with_states(scene, uninterrupted, whole).outcome.completed);

  FvmSimulation first(scene);
  std::vector<std::unique_ptr<Observer>> stop;
  stop.push_back(std::make_unique<StopAfterStep>(7));
  const RunSummary stopped = run_with_states(scene, first, parts, std::move(stop));
  REQUIRE(stopped.outcome.interrupted);
  REQUIRE(stopped.steps == 7);
  REQUIRE(fs::exists(parts / state_file_name(7)));  // the state at the interruption
  const LoadedState at_stop = read_state_file(parts / state_file_name(7));
  CHECK(at_stop.snapshot.growth_reference_dt.has_value());

  REQUIRE(resume(scene, parts).outcome.completed);
  require_same_states(whole, parts);
}

TEST_CASE("restoring a state of another grid is refused with both grids named", "[io]") {
  const fs::path dir = fresh_directory("resume-mismatch");
  const Scene scene = blast_scene();
  FvmSimulation simulation(scene);
  std::vector<std::unique_ptr<Observer>> stop;
  stop.push_back(std::make_unique<StopAfterStep>(1));
  (void)run_with_states(scene, simulation, dir, std::move(stop));
  const Scene finer = parse_scene(blast_scene_text(), "io-blast.toml", {"domain.cell_size=0.02"});
  FvmSimulation other(finer);
  CHECK_THROWS_WITH(other.restore(find_newest_state(dir).state.snapshot),
                    Catch::Contains("is not the scene's (50 x 50 cells"));
  StateSnapshot no_grid;
  CHECK_THROWS_WITH(other.restore(no_grid), Catch::Contains("no grid"));
}
