// The render observer: a scene without frames never creates a GL context (lineouts alone do
// not need one); frames and lineouts appear in the run directory with their text chunks at
// every output of a real FVM run; a failing context is reported, stops the frames and not the
// run; removed particles are found from their ids.
#include "render/render_observer.hpp"

#include <catch2/catch.hpp>
#include <sstream>

#include "render/png_io.hpp"
#include "render_fixtures.hpp"
#include "run/fvm_simulation.hpp"
#include "run/run_loop.hpp"

using namespace blast;
using namespace blast::render;

namespace {

/// A small Sod tube with outputs at 0.05 and 0.1.
Scene small_scene() {
  Scene s;
  s.name = "observer-test";
  s.domain = {0.0, 1.0, 0.0, 0.25, 0.025};
  s.ambient = {1.0, 0.0, 0.0, 1.0};
  Region right;
  right.shape = RegionShape::half_plane;
  right.point = {0.5, 0.0};
  right.normal = {1.0, 0.0};
  right.state = {0.125, 0.0, 0.0, 0.1};
  s.regions.push_back(right);
  s.time.end_time = 0.1;
  s.output.times = {0.05, 0.1};
  s.reference.kind = ReferenceKind::riemann;
  s.source_text = "# the scene text\n";
  return s;
}

struct CountingFactory {
  int calls = 0;
  GlContextFactory make() {
    return [this](GlBackend backend) {
      ++calls;
      return create_gl_context(backend);
    };
  }
};

Lineout centre_line() {
  Lineout l;
  l.name = "density";
  l.start = {0.0, 0.125};
  l.end = {1.0, 0.125};
  return l;
}

}  // namespace

TEST_CASE("a scene without frames creates no GL context", "[render]") {
  Scene scene = small_scene();
  CHECK_FALSE(scene_wants_rendering(scene));  // so tools/ build no render observer at all
  scene.lineouts.push_back(centre_line());
  REQUIRE(scene_wants_rendering(scene));
  const auto run = blast::testing::fresh_folder("no-frames");
  CountingFactory factory;
  std::ostringstream report;
  std::vector<std::unique_ptr<Observer>> observers;
  observers.push_back(std::make_unique<RenderObserver>(
      scene, RenderObserverOptions{run, "test", "", factory.make(), &report}));
  FvmSimulation simulation(scene);
  const RunSummary summary = run_simulation(scene, simulation, observers);
  CHECK(summary.outcome.completed);
  CHECK(factory.calls == 0);
  CHECK_FALSE(std::filesystem::exists(run / "frames"));
  // Lineouts at t = 0, 0.05 and 0.1.
  CHECK(std::filesystem::exists(run / "lineouts" / "density_000000.csv"));
  int csv = 0, png = 0;
  for (const auto& e : std::filesystem::directory_iterator(run / "lineouts")) {
    csv += e.path().extension() == ".csv";
    png += e.path().extension() == ".png";
  }
  CHECK(csv == 3);
  CHECK(png == 3);
  CHECK(report.str().find("0 frames, 3 lineout plots") != std::string::npos);
}

TEST_CASE("frames at every output, with provenance in the PNG", "[render]") {
  Scene scene = small_scene();
  scene.render.frames = true;
  scene.render.width = 320;
  scene.render.height = 160;
  const auto run = blast::testing::fresh_folder("frames");
  CountingFactory factory;
  std::ostringstream report;
  std::vector<std::unique_ptr<Observer>> observers;
  auto observer = std::make_unique<RenderObserver>(
      scene, RenderObserverOptions{run, "0.1.0-test", "flags", factory.make(), &report});
  const RenderObserver& render = *observer;
  observers.push_back(std::move(observer));
  FvmSimulation simulation(scene);
  const RunSummary summary = run_simulation(scene, simulation, observers);
  CHECK(summary.outcome.completed);
  CHECK(factory.calls == 1);  // one context for the whole run
  CHECK(render.frames_written() == 3);
  CHECK(render.failures() == 0);
  const auto first = run / "frames" / "density_000000.png";
  REQUIRE(std::filesystem::exists(first));
  const PngFile png = read_png(first);
  CHECK(png.image.width() == 320);
  CHECK(png.image.height() == 160);
  for (const char* key :
       {"Title", "Software", "Scene", "Time", "Step", "Field", "Range", "Colormap", "Renderer"}) {
    INFO(key);
    CHECK(png.find_text(key));
  }
  CHECK(*png.find_text("Scene") == scene.source_text);
  CHECK(*png.find_text("Step") == "0");
  CHECK(*png.find_text("Field") == "density");
  CHECK(*png.find_text("Software") == "blast 0.1.0-test");
  CHECK(png.find_text("Range")->starts_with("0.125 1"));  // first frame: the initial state
}

TEST_CASE("a render failure is reported and the run goes on", "[render]") {
  Scene scene = small_scene();
  scene.render.frames = true;
  scene.render.width = 128;
  scene.render.height = 64;
  scene.lineouts.push_back(centre_line());
  const auto run = blast::testing::fresh_folder("failure");
  int attempts = 0;
  GlContextFactory broken = [&attempts](GlBackend) -> std::unique_ptr<GlContext> {
    ++attempts;
    throw std::runtime_error("no display today");
  };
  std::ostringstream report;
  std::vector<std::unique_ptr<Observer>> observers;
  auto observer = std::make_unique<RenderObserver>(
      scene, RenderObserverOptions{run, "test", "", broken, &report});
  const RenderObserver& render = *observer;
  observers.push_back(std::move(observer));
  FvmSimulation simulation(scene);
  const RunSummary summary = run_simulation(scene, simulation, observers);
  CHECK(summary.outcome.completed);  // the simulation did not stop
  CHECK(attempts == 1);              // and frames stopped after the context failed
  CHECK(render.frames_written() == 0);
  CHECK(render.lineouts_written() == 3);  // lineouts need no context
  CHECK(report.str().find("no display today") != std::string::npos);
  CHECK(report.str().find("no more frames") != std::string::npos);
}

TEST_CASE("removed particles are found from their ids", "[render]") {
  blast::testing::TestParticles before, after;
  for (int k = 0; k < 5; ++k) before.add(0.1 * k, 0.5, 1.0, 1.0, 0.01);
  RemovalTracker tracker;
  const ParticleView first = before.view();
  CHECK(tracker.update(&first).x.empty());
  // Particles 1 and 3 leave; a new one (id 7) arrives; the order is shuffled.
  after.add(0.4, 0.5, 1.0, 1.0, 0.01);
  after.add(0.0, 0.5, 1.0, 1.0, 0.01);
  after.add(0.9, 0.9, 1.0, 1.0, 0.01);
  after.add(0.2, 0.5, 1.0, 1.0, 0.01);
  after.id = {4, 0, 7, 2};
  const ParticleView second = after.view();
  const RemovedParticles& removed = tracker.update(&second);
  REQUIRE(removed.x.size() == 2);
  CHECK(removed.x[0] == Approx(0.1));
  CHECK(removed.x[1] == Approx(0.3));
  CHECK(tracker.update(nullptr).x.size() == 4);  // all gone
}
