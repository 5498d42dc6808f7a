// Lineouts: the FVM profile is the value of the cell under each sample (piecewise constant, two
// samples per cell), particles near the segment are projected onto it and far ones left out,
// the exact Riemann curve comes with a shock tube and the Sedov-Taylor radius with a point
// blast, the CSV holds every series, the plot shows them, and a segment that leaves the domain
// is measured for a warning.
#include <catch2/catch.hpp>
#include <numbers>
#include <sstream>

#include "reference/sedov_taylor.hpp"
#include "render/lineout/lineout_writer.hpp"
#include "render/png_io.hpp"
#include "render_fixtures.hpp"

using namespace blast;
using namespace blast::render;
using blast::testing::TestGrid;
using blast::testing::TestParticles;

namespace {

/// Sod's initial state on 20 x 2 cells over [0, 1] x [0, 0.1], with its Riemann reference.
Scene sod_scene() {
  Scene s;
  s.name = "sod";
  s.domain = {0.0, 1.0, 0.0, 0.1, 0.05};
  s.ambient = {1.0, 0.0, 0.0, 1.0};
  Region right;
  right.shape = RegionShape::half_plane;
  right.point = {0.5, 0.0};
  right.normal = {1.0, 0.0};
  right.state = {0.125, 0.0, 0.0, 0.1};
  s.regions.push_back(right);
  s.reference.kind = ReferenceKind::riemann;
  s.reference.position = 0.5;
  return s;
}

TestGrid sod_grid() {
  return TestGrid(20, 2, 0.05, [](int i, int) { return i < 10 ? 1.0 : 0.125; });
}

Lineout along_x() {
  Lineout l;
  l.name = "density";
  l.start = {0.0, 0.05};
  l.end = {1.0, 0.05};
  return l;
}

}  // namespace

TEST_CASE("the FVM profile is the cell under each sample", "[render]") {
  const Scene scene = sod_scene();
  const TestGrid grid = sod_grid();
  const LineoutData data = sample_lineout(along_x(), scene, grid.view(), grid.gas, nullptr, 1e-3);
  CHECK(data.length == Approx(1.0));
  REQUIRE(data.fvm.distance.size() == 41);  // two per cell, both ends included
  for (std::size_t k = 0; k < data.fvm.distance.size(); ++k) {
    const double x = data.fvm.x[k];
    CHECK(data.fvm.value[k] == (x < 0.5 ? 1.0 : 0.125));
  }
  // The exact solution at t = 1e-3 is still the step, except within ~2e-3 of x = 0.5.
  CHECK(data.reference_label == "exact Riemann solution");
  REQUIRE(!data.reference.empty());
  for (std::size_t k = 0; k < data.reference.distance.size(); ++k) {
    const double x = data.reference.x[k];
    if (std::abs(x - 0.5) > 0.01) CHECK(data.reference.value[k] == Approx(x < 0.5 ? 1.0 : 0.125));
  }
  // Without the reference, or at t = 0, no curve.
  Lineout plain = along_x();
  plain.reference = false;
  CHECK(sample_lineout(plain, scene, grid.view(), grid.gas, nullptr, 1e-3).reference.empty());
  CHECK(sample_lineout(along_x(), scene, grid.view(), grid.gas, nullptr, 0.0).reference.empty());
}

TEST_CASE("particles near the segment are projected onto it", "[render]") {
  const Scene scene = sod_scene();
  const TestGrid grid = sod_grid();
  TestParticles p;
  p.add(0.7, 0.06, 1.0, 0.3, 0.01);   // 0.01 from the line: in (reach = one cell, 0.05)
  p.add(0.2, 0.049, 1.0, 0.9, 0.01);  // in
  p.add(0.4, 0.11, 1.0, 0.5, 0.01);   // 0.06 away: out
  const ParticleView view = p.view();
  const LineoutData data = sample_lineout(along_x(), scene, grid.view(), grid.gas, &view, 1e-3);
  REQUIRE(data.sph.distance.size() == 2);
  CHECK(data.sph.distance[0] == Approx(0.2));  // sorted along the line
  CHECK(data.sph.value[0] == 0.9);
  CHECK(data.sph.distance[1] == Approx(0.7));
  Lineout wide = along_x();
  wide.particle_distance = 0.1;
  CHECK(sample_lineout(wide, scene, grid.view(), grid.gas, &view, 1e-3).sph.distance.size() == 3);
}

TEST_CASE("without a grid a lineout has the particles and the exact curve", "[render]") {
  const Scene scene = sod_scene();
  TestParticles p;
  p.add(0.7, 0.05, 1.0, 0.3, 0.01);
  const ParticleView view = p.view();
  const IdealGas gas;
  const LineoutData data = sample_lineout(along_x(), scene, nullptr, gas, &view, 0.1);
  CHECK(data.fvm.empty());
  CHECK(data.sph.distance.size() == 1);
  CHECK(data.reference.distance.size() > 100);
}

TEST_CASE("a point blast marks the Sedov-Taylor shock radius", "[render]") {
  Scene scene;
  scene.name = "sedov";
  scene.domain = {0.0, 1.0, 0.0, 1.0, 0.05};
  scene.ambient = {1.0, 0.0, 0.0, 1e-5};
  Region charge;
  charge.shape = RegionShape::circle;
  charge.center = {0.5, 0.5};
  charge.radius = 0.02;
  charge.energy = 1.0;
  scene.regions.push_back(charge);
  scene.probes.center = std::array<double, 2>{0.5, 0.5};
  scene.reference.kind = ReferenceKind::sedov;
  const TestGrid grid(20, 20, 0.05, [](int, int) { return 1.0; });
  Lineout diameter;
  diameter.name = "across";
  diameter.start = {0.0, 0.5};
  diameter.end = {1.0, 0.5};
  const double t = 0.05;
  const double radius = sedov_taylor_radius(1.0, 1.0, t, 1.4);
  const LineoutData data = sample_lineout(diameter, scene, grid.view(), grid.gas, nullptr, t);
  REQUIRE(data.shock_crossings.size() == 2);
  CHECK(data.shock_crossings[0] == Approx(0.5 - radius));
  CHECK(data.shock_crossings[1] == Approx(0.5 + radius));
  CHECK(data.reference_label == "Sedov-Taylor shock radius");
  const std::string csv = lineout_csv(diameter, data);
  CHECK(csv.find("sedov_shock,") != std::string::npos);
}

TEST_CASE("CSV and plot of a lineout", "[render]") {
  const Scene scene = sod_scene();
  const TestGrid grid = sod_grid();
  TestParticles p;
  p.add(0.7, 0.05, 1.0, 0.3, 0.01);
  const ParticleView view = p.view();
  const Lineout l = along_x();
  const LineoutData data = sample_lineout(l, scene, grid.view(), grid.gas, &view, 0.1);
  const std::string csv = lineout_csv(l, data);
  std::istringstream lines(csv);
  std::string header;
  std::getline(lines, header);
  CHECK(header == "series,distance,x,y,density");
  int fvm = 0, sph = 0, exact = 0;
  for (std::string line; std::getline(lines, line);) {
    fvm += line.starts_with("fvm,");
    sph += line.starts_with("sph,");
    exact += line.starts_with("exact,");
    CHECK(std::count(line.begin(), line.end(), ',') == 4);
  }
  CHECK(fvm == 41);
  CHECK(sph == 1);
  CHECK(exact > 100);

  const Font font = embedded_font(12);
  const Image plot = lineout_plot(l, data, scene.name, 0.1, 12, font);
  CHECK(plot.width() == l.width);
  CHECK(plot.height() == l.height);
  int blue = 0, orange = 0;
  for (int y = 0; y < plot.height(); ++y) {
    for (int x = 0; x < plot.width(); ++x) {
      const Rgba c = plot.at(x, y);
      blue += c == Rgba{31, 119, 180, 255};
      orange += c == Rgba{230, 110, 10, 255};
    }
  }
  CHECK(blue > 200);  // the FVM line
  CHECK(orange > 5);  // the particle dot and its legend swatch

  const auto folder = blast::testing::fresh_folder("lineout");
  write_lineout_files(folder / "density_000012", l, data, plot, {1, {{"Title", "lineout"}}});
  CHECK(std::filesystem::exists(folder / "density_000012.csv"));
  CHECK(read_png(folder / "density_000012.png").image == plot);
}

TEST_CASE("the part of a lineout outside the domain is measured", "[render]") {
  const TestGrid grid = sod_grid();
  Lineout l = along_x();
  CHECK(lineout_outside_fraction(l, grid.geometry) == 0.0);
  l.end = {2.0, 0.05};
  CHECK(lineout_outside_fraction(l, grid.geometry) == Approx(0.5).margin(0.01));
}
