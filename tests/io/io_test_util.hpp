// Helpers shared by the state-file tests: a small FVM blast scene with several outputs, running it
// with the state writer, and bitwise comparison of saved states (scratch folders: test_files.hpp).
#pragma once

#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "../test_files.hpp"
#include "io/state_file.hpp"
#include "io/state_observer.hpp"
#include "run/fvm_simulation.hpp"
#include "run/run_loop.hpp"
#include "scene/scene_parser.hpp"

namespace blast::test {

namespace fs = std::filesystem;

/// A 40 x 40 point blast with five outputs and [states] on: a few dozen steps, with first-step,
/// growth-capped and output-clipped steps, so that a restart must get all of them right.
inline std::string blast_scene_text(const std::string& extra = "") {
  return R"([scene]
name = "io-blast"

[domain]
x = [0.0, 1.0]
y = [0.0, 1.0]
cell_size = 0.025
boundary = "reflect"

[ambient]
density = 1.0
pressure = 1e-3

[[region]]
shape = "circle"
center = [0.4, 0.55]
radius = 0.06
density = 1.0
energy = 0.2

[time]
end = 0.06

[output]
times = [0.01, 0.02, 0.03, 0.045]
progress = false

[probes]
enabled = false

[states]
enabled = true
)" + extra;
}

inline Scene blast_scene(const std::string& extra = "") {
  return parse_scene(blast_scene_text(extra), "io-blast.toml");
}

/// A run's view of `simulation` at `time` and `step`, nothing else set.
inline RunView view_of(const Scene& scene, const Simulation& simulation, double time, long step) {
  return RunView{scene, simulation, time, step, 0.0, StepLimit::stable, 0.0, std::nullopt};
}

/// Bits of doubles compared, so that NaN == NaN and -0 != +0.
inline bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

/// Requires every field of two snapshots to be bit-identical.
inline void require_identical(const StateSnapshot& a, const StateSnapshot& b) {
  CHECK(a.time == b.time);
  CHECK(a.step == b.step);
  CHECK(a.dt == b.dt);
  CHECK(a.growth_reference_dt == b.growth_reference_dt);
  CHECK(a.gamma == b.gamma);
  REQUIRE(a.grid.has_value() == b.grid.has_value());
  if (a.grid) {
    const auto &g = *a.grid, &h = *b.grid;
    CHECK(g.nx == h.nx);
    CHECK(g.ny == h.ny);
    CHECK(g.x_min == h.x_min);
    CHECK(g.y_min == h.y_min);
    CHECK(g.dx == h.dx);
    CHECK(g.dy == h.dy);
    CHECK(same_bits(g.density, h.density));
    CHECK(same_bits(g.momentum_x, h.momentum_x));
    CHECK(same_bits(g.momentum_y, h.momentum_y));
    CHECK(same_bits(g.energy, h.energy));
    CHECK(g.region == h.region);
  }
  REQUIRE(a.particles.has_value() == b.particles.has_value());
  if (a.particles) {
    const auto &p = *a.particles, &q = *b.particles;
    CHECK(p.id == q.id);
    CHECK(same_bits(p.position_x, q.position_x));
    CHECK(same_bits(p.position_y, q.position_y));
    CHECK(same_bits(p.velocity_x, q.velocity_x));
    CHECK(same_bits(p.velocity_y, q.velocity_y));
    CHECK(same_bits(p.density, q.density));
    CHECK(same_bits(p.pressure, q.pressure));
    CHECK(same_bits(p.internal_energy, q.internal_energy));
    CHECK(same_bits(p.mass, q.mass));
    CHECK(same_bits(p.smoothing_length, q.smoothing_length));
    CHECK(p.region == q.region);
    CHECK(p.next_id == q.next_id);
  }
}

/// Runs `scene` with the state writer into `states_dir` (plus `extra` observers).
inline RunSummary run_with_states(const Scene& scene, Simulation& simulation,
                                  const fs::path& states_dir,
                                  std::vector<std::unique_ptr<Observer>> extra = {},
                                  const RunStart& start = {}) {
  std::vector<std::unique_ptr<Observer>> observers;
  observers.push_back(std::make_unique<StateObserver>(
      states_dir, scene, start.step > 0 ? std::optional<long>(start.step) : std::nullopt));
  for (auto& o : extra) observers.push_back(std::move(o));
  clear_stop_request();
  RunSummary summary = run_simulation(scene, simulation, observers, start);
  clear_stop_request();
  return summary;
}

}  // namespace blast::test
