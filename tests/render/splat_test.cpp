// Splatting: the total of a splatted quantity (sum of pixel values x pixel area) equals the sum
// of the particles' amounts at every resolution, including non-square pixels and particles
// much smaller than a pixel (sarracen #49, py-sphviewer #16, yt #2571); a particle lands on the
// pixel under it; the Shepard sum of a particle lattice is 1 inside; and points mode puts a
// particle on its pixel with its region colour.
#include <omp.h>

#include <catch2/catch.hpp>
#include <random>

#include "render/particle_layer.hpp"
#include "render/particle_splat.hpp"
#include "render_fixtures.hpp"

using namespace blast;
using namespace blast::render;
using blast::testing::TestParticles;

namespace {

double layer_total(const SplatLayers& s, int channel) {
  double total = 0.0;
  for (int j = 0; j < s.height; ++j) {
    for (int i = 0; i < s.width; ++i) total += s.at(channel, i, j);
  }
  return total * s.pixel_area;
}

SplatLayers splat_mass(const TestParticles& p, const PixelMapping& map) {
  std::vector<float> amounts(p.m.begin(), p.m.end());
  return splat_particles(map, {p.x.size(), p.x.data(), p.y.data(), p.h.data(), 1, amounts});
}

}  // namespace

TEST_CASE("splatted mass does not depend on the image resolution", "[render]") {
  // Particles of very different sizes, well inside the view: from 1/50 of a pixel at the
  // coarsest resolution to many pixels at the finest.
  TestParticles p;
  std::mt19937 random(3);
  std::uniform_real_distribution<double> position(0.2, 0.8), mass(0.5, 2.0);
  std::uniform_real_distribution<double> log_h(std::log(1e-4), std::log(0.05));
  double total = 0.0;
  for (int k = 0; k < 2000; ++k) {
    p.add(position(random), position(random), mass(random), 1.0, std::exp(log_h(random)));
    total += p.m.back();
  }
  const ViewWindow view{0.0, 1.0, 0.0, 1.0};
  for (auto [w, h] : {std::pair{16, 16}, std::pair{97, 61}, std::pair{256, 256},
                      std::pair{1024, 1024}, std::pair{333, 1000}}) {
    INFO(w << " x " << h);
    const SplatLayers s = splat_mass(p, {view, w, h});
    CHECK(layer_total(s, 0) == Approx(total).epsilon(2e-5));
  }
}

TEST_CASE("splatting gives the same bytes on one thread and on several", "[render]") {
  // Enough particles for several threads, some reaching further than a strip of rows allows
  // (they are splatted after the strips), some partly outside the view.
  TestParticles p;
  std::mt19937 random(11);
  std::uniform_real_distribution<double> position(-0.05, 1.05), mass(0.5, 2.0);
  std::uniform_real_distribution<double> log_h(std::log(1e-4), std::log(0.02));
  for (int k = 0; k < 40000; ++k) {
    p.add(position(random), position(random), mass(random), 1.0, std::exp(log_h(random)));
  }
  p.h[17] = 0.3;  // reaches over much of the image
  const PixelMapping map{{0.0, 1.0, 0.0, 1.0}, 300, 256};
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const SplatLayers one = splat_mass(p, map);
  omp_set_num_threads(std::max(2, threads));
  const SplatLayers several = splat_mass(p, map);
  omp_set_num_threads(threads);
  CHECK(one.values == several.values);
}

TEST_CASE("a particle splats onto the pixels around it, symmetrically", "[render]") {
  TestParticles p;
  p.add(0.55, 0.25, 1.0, 1.0, 0.08);  // the centre of pixel (5, 2) of a 10 x 10 view
  const SplatLayers s = splat_mass(p, {{0.0, 1.0, 0.0, 1.0}, 10, 10});
  float peak = 0.0f;
  int pi = -1, pj = -1;
  for (int j = 0; j < 10; ++j) {
    for (int i = 0; i < 10; ++i) {
      if (s.at(0, i, j) > peak) peak = s.at(0, i, j), pi = i, pj = j;
    }
  }
  CHECK(pi == 5);
  CHECK(pj == 2);  // rows count from the bottom, as y does
  CHECK(s.at(0, 4, 2) == Approx(s.at(0, 6, 2)));
  CHECK(s.at(0, 5, 1) == Approx(s.at(0, 5, 3)));
  CHECK(s.at(0, 5, 0) / s.at(0, 5, 2) == Approx(std::exp(-6.25)).epsilon(1e-4));  // r = 2.5h
  CHECK(s.at(0, 9, 2) == 0.0f);  // r = 0.4 = 5h: beyond the cut at 3h
  // The support (3h = 0.24) lies inside the view: the whole particle is in the image.
  CHECK(layer_total(s, 0) == Approx(1.0).epsilon(1e-6));

  // A particle far smaller than a pixel goes whole into the pixel that holds it.
  TestParticles tiny;
  tiny.add(0.31, 0.77, 2.0, 1.0, 1e-6);
  const SplatLayers t = splat_mass(tiny, {{0.0, 1.0, 0.0, 1.0}, 10, 10});
  CHECK(t.at(0, 3, 7) == Approx(2.0 / 0.01));
  CHECK(layer_total(t, 0) == Approx(2.0));
}

TEST_CASE("the Shepard sum of a particle lattice is one inside it", "[render]") {
  TestParticles p;
  const double spacing = 0.01;
  for (int j = 0; j < 100; ++j) {
    for (int i = 0; i < 100; ++i) {
      p.add((i + 0.5) * spacing, (j + 0.5) * spacing, spacing * spacing, 1.0, 1.3 * spacing);
    }
  }
  std::vector<float> volume(p.x.size(), static_cast<float>(spacing * spacing));
  const SplatLayers s =
      splat_particles({{0.0, 1.0, 0.0, 1.0}, 200, 200},
                      {p.x.size(), p.x.data(), p.y.data(), p.h.data(), 1, volume});
  for (int j = 40; j < 160; j += 7) {
    for (int i = 40; i < 160; i += 11) CHECK(s.at(0, i, j) == Approx(1.0).epsilon(0.03));
  }
}

TEST_CASE("points mode puts a particle on its pixel in its region colour", "[render]") {
  TestParticles p;
  p.add(0.25, 0.75, 1.0, 1.0, 0.01, ParticleRegion::boundary);  // pixel (2, 7)
  p.add(0.85, 0.15, 1.0, 1.0, 0.01, ParticleRegion::injected);  // pixel (8, 1)
  ParticleStyle style;
  style.mode = ParticleMode::points;
  style.point_size = 1;
  style.opacity = 1.0;
  const auto layer = particle_layer({{0.0, 1.0, 0.0, 1.0}, 10, 10}, p.view(), style, {});
  auto pixel = [&](int i, int j) {
    const std::uint8_t* q = &layer[(static_cast<std::size_t>(j) * 10 + i) * 4];
    return Rgba{q[0], q[1], q[2], q[3]};
  };
  CHECK(pixel(2, 7) == Rgba{0, 220, 255, 255});   // boundary: cyan
  CHECK(pixel(8, 1) == Rgba{255, 60, 220, 255});  // injected: magenta
  int coloured = 0;
  for (std::size_t k = 3; k < layer.size(); k += 4) coloured += layer[k] > 0;
  CHECK(coloured == 2);
}
