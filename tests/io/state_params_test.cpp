// The [states] scene section: defaults agree with StateControls, keys are validated, and the
// resolved scene lists them.
#include "io/state_params.hpp"

#include <catch2/catch.hpp>

#include "io/state_directory.hpp"
#include "io/state_reader.hpp"
#include "io_test_util.hpp"
#include "scene/scene_error.hpp"

using namespace blast;
using namespace blast::test;

TEST_CASE("[states] defaults agree with StateControls and every key is read", "[io]") {
  const std::string without = blast_scene_text();
  const Scene defaults = parse_scene(without.substr(0, without.find("[states]")), "a.toml");
  CHECK(defaults.states == StateControls{});
  CHECK_FALSE(defaults.states.enabled);
  CHECK(defaults.states.compression == 0);

  const Scene s = blast_scene(
      "compression = 4\nprimitives = true\nevery_outputs = 2\n"
      "wall_interval = 600.0\n");
  CHECK(s.states.enabled);
  CHECK(s.states.compression == 4);
  CHECK(s.states.primitives);
  CHECK(s.states.every_outputs == 2);
  CHECK(s.states.wall_interval == 600.0);
  // The resolved scene reads back the same.
  CHECK(parse_scene(resolved_scene_toml(s), "resolved.toml").states == s.states);
}

TEST_CASE("[states] values out of range are errors naming the key", "[io]") {
  CHECK_THROWS_WITH(blast_scene("compression = 10\n"),
                    Catch::Contains("[states] compression = 10 must be in [0, 9]"));
  CHECK_THROWS_WITH(blast_scene("every_outputs = 0\n"), Catch::Contains("every_outputs"));
  CHECK_THROWS_WITH(blast_scene("compresion = 1\n"),
                    Catch::Contains("unknown key 'compresion' (did you mean 'compression'?)"));
}

TEST_CASE("every_outputs thins the interval outputs, listed times, first and last always written",
          "[io]") {
  const auto states_at = [](const std::string& name, const std::string& outputs) {
    const fs::path dir = fresh_directory(name);
    std::string text = blast_scene_text("every_outputs = 2\n");
    const std::string listed = "times = [0.01, 0.02, 0.03, 0.045]";
    text.replace(text.find(listed), listed.size(), outputs);
    const Scene scene = parse_scene(text, name + ".toml");
    FvmSimulation simulation(scene);
    REQUIRE(run_with_states(scene, simulation, dir).outcome.completed);
    std::vector<double> times;
    for (const auto& f : list_state_files(dir)) times.push_back(read_state_header(f.path).time);
    return times;
  };
  // Interval outputs 0.0125, 0.025, 0.0375, 0.05 and the end 0.06: the 2nd, the 4th and the
  // end, plus the start.
  CHECK(states_at("every-outputs", "interval = 0.0125") ==
        std::vector<double>{0.0, 0.025, 0.05, 0.06});
  // Listed times (the paper's lineout times) are wanted whatever the thinning.
  CHECK(states_at("every-outputs-listed", "times = [0.01, 0.02, 0.03, 0.045]") ==
        std::vector<double>{0.0, 0.01, 0.02, 0.03, 0.045, 0.06});
}

TEST_CASE("wall_interval adds restart states between the outputs", "[io]") {
  const fs::path dir = fresh_directory("wall-interval");
  const Scene scene = blast_scene("every_outputs = 100\nwall_interval = 1e-9\n");
  FvmSimulation simulation(scene);
  const RunSummary summary = run_with_states(scene, simulation, dir);
  REQUIRE(summary.outcome.completed);
  // Every step is past the (tiny) wall interval: one state per step, plus the initial one.
  CHECK(list_state_files(dir).size() == static_cast<std::size_t>(summary.steps) + 1);
}
