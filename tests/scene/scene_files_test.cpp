// The scenes shipped in scenes/ are valid and say what they claim.
#include <catch2/catch.hpp>
#include <filesystem>
#include <numbers>

#include "scene_test_util.hpp"

using namespace blast;

namespace {
Scene shipped(const std::string& name) {
  return load_scene(std::string(BLAST_SOURCE_DIR) + "/scenes/" + name + ".toml");
}
}  // namespace

TEST_CASE("every shipped scene parses and survives the resolved round trip", "[scene][files]") {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(BLAST_SOURCE_DIR "/scenes")) {
    if (entry.path().extension() != ".toml") continue;
    INFO(entry.path().string());
    Scene s;
    REQUIRE_NOTHROW(s = load_scene(entry.path().string()));
    CHECK(s.name == entry.path().stem().string());  // run folder = file name
    Scene again = parse_scene(resolved_scene_toml(s), s.source_path);
    again.source_text = s.source_text;
    CHECK(again == s);
    ++count;
  }
  CHECK(count >= 11);
}

TEST_CASE("Sod along x and along y are transposes", "[scene][files]") {
  const Scene x = shipped("sod-x"), y = shipped("sod-y");
  CHECK(x.domain.cells_x() == 100);
  CHECK(x.domain.cells_y() == 4);
  CHECK(y.domain.cells_x() == 4);
  CHECK(y.domain.cells_y() == 100);
  CHECK(x.fvm.limiter == SlopeLimiter::mc);
  CHECK(x.reference.kind == ReferenceKind::riemann);
  CHECK(y.reference.direction == "y");
  CHECK(x.regions.at(0).normal == std::array{1.0, 0.0});
  CHECK(y.regions.at(0).normal == std::array{0.0, 1.0});
  CHECK(x.regions[0].state == y.regions[0].state);
}

TEST_CASE("the Toro tests have the Table 4.1 end times", "[scene][files]") {
  const double end[5] = {0.25, 0.15, 0.012, 0.035, 0.035};
  for (int i = 0; i < 5; ++i) {
    const Scene s = shipped("toro-" + std::to_string(i + 1));
    CHECK(s.time.end_time == end[i]);
    CHECK(s.domain.cells_x() == 200);
    CHECK(s.domain.cells_y() == 4);
    CHECK(s.reference.position == 0.5);
  }
  CHECK(shipped("toro-5").regions.at(0).state.velocity_x == -6.19633);
}

TEST_CASE("the Sedov charge holds energy 1", "[scene][files]") {
  const Scene s = shipped("sedov");
  CHECK(s.domain.cells_x() == 128);
  const Region& charge = s.regions.at(0);
  CHECK(charge.state.pressure == Approx(0.4 / (std::numbers::pi * 1e-4)));
  CHECK(s.reference.kind == ReferenceKind::sedov);
  CHECK(*s.probes.center == std::array{0.5, 0.5});
}

TEST_CASE("the 2D Riemann problem has four quadrant states", "[scene][files]") {
  const Scene s = shipped("riemann2d-3");
  CHECK(s.domain.cells_x() == 400);
  CHECK(s.regions.size() == 3);
  CHECK(s.ambient == GasState{0.138, 1.206, 1.206, 0.029});
}

TEST_CASE("the paper's blasts (Table 1)", "[scene][files]") {
  const Scene one = shipped("blast-1kt-fvm"), ten = shipped("blast-10kt-fvm");
  // Up to 150 m and 250 m at 20 cm: the growing domain enlarges them only as the shock needs.
  CHECK(one.domain.cells_x() == 750);
  CHECK(ten.domain.cells_x() == 1250);
  for (const Scene* s : {&one, &ten}) {
    CHECK(s->ambient.pressure == 102000.0);
    CHECK(s->fvm.limiter == SlopeLimiter::mc_fourth_order);
    CHECK(s->output.times == std::vector{18e-6, 100e-6, 225e-6, 631e-6, 1e-3});
    CHECK(*s->probes.center == std::array{0.0, 0.0});
  }
  CHECK(one.regions.at(0).radius == 0.288);
  CHECK(one.regions.at(0).state.pressure == 2.11e13);
  CHECK(ten.regions.at(0).radius == 0.372);
  CHECK(ten.regions.at(0).state.pressure == 1.224e14);
}

TEST_CASE("the paper's blasts run as its baselines: Eq. 25 and the growing domain",
          "[scene][files]") {
  for (const char* name : {"blast-1kt-fvm", "blast-1kt-sph", "blast-10kt-fvm", "blast-10kt-sph"}) {
    INFO(name);
    const Scene s = shipped(name);
    const bool ten = std::string(name).starts_with("blast-10kt");
    CHECK(s.timestep.rule == TimestepRule::paper);
    CHECK(s.timestep.dt_initial == (ten ? 3.125e-11 : 6.25e-11));  // sec. 5
    CHECK(s.timestep.schedule_end == 18e-6);
    CHECK(s.growth.enabled);
    CHECK(s.growth.initial_size == 10.0);  // sec. 5.1
    CHECK(s.growth.increments == std::vector{5.0, 10.0, 25.0});
    CHECK(s.growth.limits == std::vector{50.0, 100.0});
    CHECK(s.output.times == std::vector{18e-6, 100e-6, 225e-6, 631e-6, 1e-3});
    CHECK(s.domain.symmetry == DomainSymmetry::none);  // full domain unless asked
  }
}
