// A run interrupted and resumed from its newest state ends in a state bit-identical to an
// uninterrupted run's (FVM and SPH), whether it stopped at an output time or between outputs.
#include <catch2/catch.hpp>

#include <string>

#include "io/state_directory.hpp"
#include "io/state_reader.hpp"
#include "io_test_util.hpp"
#include "hybrid/hybrid_simulation.hpp"
#include "sph/sph_simulation.hpp"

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

/// The hybrid's count of held cells (HybridCounters::held_cells) when the run reaches `time`, and
/// at the end.
class HeldCells final : public Observer {
 public:
  explicit HeldCells(double time) : time_(time) {}
  std::string name() const override { return "held cells"; }
  void on_step(const RunView& view) override {
    const auto& hybrid = dynamic_cast<const HybridSimulation&>(view.simulation);
    const long held = hybrid.hybrid_counters().held_cells;
    if (view.time <= time_) at_time_ = held;
    at_end_ = held;
  }
  long at_time_ = 0, at_end_ = 0;

 private:
  double time_;
};

/// Runs the scene from its newest state in `dir` to the end.
template <class Method = FvmSimulation>
RunSummary resume(const Scene& scene, const fs::path& dir) {
  const NewestState newest = find_newest_state(dir);
  Method simulation(scene);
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

/// Small SPH scenes with several outputs: a Sod tube one strip high (frozen boundary layers at
/// the ends, periodic across: periodic ghosts), and a blast in a box with reflecting walls
/// (mirror ghosts, particles near the corners), with the conduction on.
std::string sph_tube_text() {
  return R"([scene]
name = "io-sph-tube"
method = "sph"

[domain]
x = [-0.5, 0.5]
y = [0.0, 0.04]
cell_size = 0.01
boundary = "outflow"
boundary_y_low = "periodic"
boundary_y_high = "periodic"

[ambient]
density = 1.0
pressure = 1.0

[[region]]
shape = "half-plane"
point = [0.0, 0.0]
normal = [1.0, 0.0]
density = 0.125
pressure = 0.1

[time]
end = 0.08

[output]
times = [0.02, 0.04, 0.06]
progress = false

[probes]
enabled = false

[states]
enabled = true
)";
}

std::string sph_box_text() {
  return R"([scene]
name = "io-sph-box"
method = "sph"

[domain]
x = [0.0, 1.0]
y = [0.0, 1.0]
cell_size = 0.05
boundary = "reflect"

[ambient]
density = 1.0
pressure = 0.01

[[region]]
shape = "circle"
center = [0.4, 0.55]
radius = 0.15
density = 1.0
pressure = 1.0

[sph]
g1 = 0.1

[time]
end = 0.12

[output]
times = [0.03, 0.06, 0.09]
progress = false

[probes]
enabled = false

[states]
enabled = true
)";
}

/// A Sedov blast on a growing SPH quadrant: the box grows at steps 10, 16 and 21 (t = 0.01,
/// 0.040, 0.078), once before the stop at the second output and twice after it. (Resumed, the
/// box used to be the first one, and the states differed from the uninterrupted run's.)
std::string sph_growing_text() {
  return R"([scene]
name = "io-sph-growing"
method = "sph"

[domain]
x = [-1.0, 1.0]
y = [-1.0, 1.0]
cell_size = 0.03125
boundary = "outflow"
symmetry = "quadrant"

[domain_growth]
enabled = true
initial_size = 0.5
increments = [0.25]
limits = []

[ambient]
density = 1.0
pressure = 1e-5

[[region]]
shape = "circle"
center = [0.0, 0.0]
radius = 0.04
density = 1.0
energy = 1.0

[probes]
enabled = false
center = [0.0, 0.0]

[time]
end = 0.08

[output]
times = [0.01, 0.02, 0.05]
progress = false

[states]
enabled = true
)";
}

/// A hybrid scene on [-1, 1]^2 (cells of 0.1, outflow sides): ambient density 1 at
/// `ambient_pressure`, a circle of `radius` at density 1 and `charge_pressure`, states at the
/// output `times` (the values as TOML literals).
std::string hybrid_circle_text(const std::string& name, const std::string& ambient_pressure,
                               const std::string& radius, const std::string& charge_pressure,
                               const std::string& end, const std::string& times) {
  return "[scene]\nname = \"" + name + "\"\nmethod = \"hybrid\"\n\n" +
         "[domain]\nx = [-1.0, 1.0]\ny = [-1.0, 1.0]\ncell_size = 0.1\nboundary = \"outflow\"\n\n" +
         "[ambient]\ndensity = 1.0\npressure = " + ambient_pressure + "\n\n" +
         "[[region]]\nshape = \"circle\"\ncenter = [0.0, 0.0]\nradius = " + radius +
         "\ndensity = 1.0\npressure = " + charge_pressure + "\n\n[time]\nend = " + end +
         "\n\n[output]\ntimes = " + times + "\nprogress = false\n\n" +
         "[probes]\nenabled = false\n\n[states]\nenabled = true\n";
}

/// A small hybrid blast: particles are laid as the band moves out with the shock and leave it
/// behind.
std::string hybrid_blast_text() {
  return hybrid_circle_text("io-hybrid-blast", "0.01", "0.15", "10.0", "0.06",
                            "[0.015, 0.03, 0.045]");
}

/// A weak pulse under the hybrid: the band is laid around it, grows, shrinks and goes as the
/// pulse weakens below the thresholds (no particle is left from t = 0.57). At the second output
/// (t = 0.3) the newest particles are gone: 3904 particles, ids below 3904, and the next id
/// 4992, so a resumed run that counted on from the largest saved id gave the particles laid at
/// t = 0.45 other ids than the uninterrupted run.
std::string hybrid_pulse_text() {
  return hybrid_circle_text("io-hybrid-pulse", "1.0", "0.3", "1.3", "0.6", "[0.15, 0.3, 0.45]");
}

/// Sod's tube under the hybrid (tests/stability/particle_2d_test.cpp's outflow case, 50 x 4
/// cells): behind and ahead of its contact cells leave the SPH region in gaps of the band and
/// are held (hold_fraction).
std::string hybrid_sod_text(const std::string& end, const std::string& times) {
  return "[scene]\nname = \"io-hybrid-sod\"\nmethod = \"hybrid\"\n\n"
         "[domain]\nx = [0.0, 1.0]\ny = [0.0, 0.08]\ncell_size = 0.02\nboundary = \"outflow\"\n"
         "boundary_y_low = \"periodic\"\nboundary_y_high = \"periodic\"\n\n"
         "[ambient]\ndensity = 1.0\npressure = 1.0\n\n"
         "[[region]]\nshape = \"half-plane\"\npoint = [0.3, 0.0]\nnormal = [1.0, 0.0]\n"
         "density = 0.125\npressure = 0.1\n\n[hybrid]\nbeta = 4\n\n[time]\nend = " +
         end + "\n\n[output]\ntimes = " + times + "\nprogress = false\n\n" +
         "[probes]\nenabled = false\n\n[states]\nenabled = true\n";
}

/// Runs the SPH (or hybrid) scene uninterrupted, then stopped (at its second output, or after
/// step 5) and resumed, and requires the two series of states to be bit-identical.
template <class Method = SphSimulation>
void check_sph_resume(const std::string& text, const std::string& name, bool at_output) {
  const Scene scene = parse_scene(text, name + ".toml");
  const fs::path whole = fresh_directory(name + "-whole"), parts = fresh_directory(name + "-parts");
  Method uninterrupted(scene);
  const RunSummary reference = run_with_states(scene, uninterrupted, whole);
  REQUIRE(reference.outcome.completed);
  REQUIRE(reference.steps > 8);  // several steps on each side of the interruption

  Method first(scene);
  std::vector<std::unique_ptr<Observer>> stop;
  if (at_output) {
    stop.push_back(std::make_unique<StopAtOutput>(2));
  } else {
    stop.push_back(std::make_unique<StopAfterStep>(5));
  }
  const RunSummary stopped = run_with_states(scene, first, parts, std::move(stop));
  REQUIRE(stopped.outcome.interrupted);
  REQUIRE(stopped.steps < reference.steps);

  const RunSummary resumed = resume<Method>(scene, parts);
  REQUIRE(resumed.outcome.completed);
  CHECK(resumed.steps == reference.steps);
  require_same_states(whole, parts);
}

}  // namespace

TEST_CASE("an SPH run stopped and resumed ends bit-identical", "[io][sph]") {
  SECTION("tube, stopped at an output") { check_sph_resume(sph_tube_text(), "io-sph-tube", true); }
  SECTION("tube, stopped between outputs") {
    check_sph_resume(sph_tube_text(), "io-sph-tube-step", false);
  }
  SECTION("growing quadrant, stopped at an output after a growth") {
    check_sph_resume(sph_growing_text(), "io-sph-growing", true);
  }
  SECTION("box with reflecting walls, stopped between outputs") {
    check_sph_resume(sph_box_text(), "io-sph-box", false);
  }
}

TEST_CASE("a hybrid run stopped and resumed ends bit-identical", "[io][hybrid]") {
  SECTION("stopped at an output") {
    check_sph_resume<HybridSimulation>(hybrid_blast_text(), "io-hybrid", true);
  }
  SECTION("stopped between outputs") {
    check_sph_resume<HybridSimulation>(hybrid_blast_text(), "io-hybrid-step", false);
  }
  SECTION("a pulse whose particles come and go, stopped at an output") {
    check_sph_resume<HybridSimulation>(hybrid_pulse_text(), "io-hybrid-pulse", true);
  }
  SECTION("Sod's tube with cells held as they would leave the region, stopped at an output") {
    // The hold (hold_fraction, the default) reads the cell regions of the step before, which
    // the state carries. It holds cells after the stop (t = 0.3) as well as before it
    // (measured: 84 cell-steps to t = 0.3, 276 to the end).
    const std::string text = hybrid_sod_text("0.4", "[0.25, 0.3, 0.35]");
    const Scene scene = parse_scene(text, "io-hybrid-sod.toml");
    HybridSimulation simulation(scene);
    std::vector<std::unique_ptr<Observer>> observers;
    observers.push_back(std::make_unique<HeldCells>(0.3));
    const auto& held = static_cast<const HeldCells&>(*observers.back());
    REQUIRE(run_simulation(scene, simulation, observers).outcome.completed);
    CHECK(held.at_time_ > 0);
    CHECK(held.at_end_ > held.at_time_);
    check_sph_resume<HybridSimulation>(text, "io-hybrid-sod", true);
  }
  SECTION(
      "the pulse without the hold (hold_fraction 0, as the blast scenes), stopped between "
      "outputs") {
    check_sph_resume<HybridSimulation>(hybrid_pulse_text() + "\n[hybrid]\nhold_fraction = 0\n",
                                       "io-hybrid-pulse-unheld", false);
  }
}

TEST_CASE("restoring SPH from a state without particles or of another gamma is refused",
          "[io][sph]") {
  const Scene scene = parse_scene(sph_tube_text(), "io-sph-tube.toml");
  SphSimulation simulation(scene);
  StateSnapshot none;
  CHECK_THROWS_WITH(simulation.restore(none), Catch::Contains("no particles"));
  StateSnapshot grid;
  grid.grid = StateSnapshot::Grid{};
  CHECK_THROWS_WITH(simulation.restore(grid), Catch::Contains("has a grid"));
  StateSnapshot other;
  other.gamma = 5.0 / 3.0;
  other.particles = StateSnapshot::Particles{};
  other.particles->id = {0};
  CHECK_THROWS_WITH(simulation.restore(other), Catch::Contains("gamma"));
}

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
