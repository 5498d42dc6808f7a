// bench_render: the renderer's cost per frame, for the target (<= 50 ms per 1024^2 frame
// with 1M particles on a 2-core machine, PNG compression excluded and reported apart).
//
// The scene: a 1024 x 1024 grid holding a blast-like density (a ring), and 1M particles in an
// annulus around it at 1.3 h / spacing (the hybrid's SPH band around the shock). The GL context
// is made once, before timing. Counters give the phases' mean wall and CPU time in ms; the CPU
// column is the whole process's (all threads, llvmpipe's included), steadier than wall time on
// a shared machine.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "render/frame_renderer.hpp"
#include "render/png_io.hpp"

namespace {

using namespace blast;
using namespace blast::render;

struct BlastState {
  GridGeometry geometry;
  ConservedFields conserved;
  IdealGas gas{1.4};
  std::vector<std::int64_t> id;
  std::vector<double> x, y, vx, vy, rho, p, e, m, h;
  std::vector<std::int8_t> region;
  Scene scene;

  BlastState(int cells, std::size_t particles) {
    geometry.nx = geometry.ny = cells;
    geometry.dx = geometry.dy = 1.0 / cells;
    conserved.resize(geometry.size());
    for (int j = -geometry.ghost_cells; j < cells + geometry.ghost_cells; ++j) {
      for (int i = -geometry.ghost_cells; i < cells + geometry.ghost_cells; ++i) {
        const double r = std::hypot(geometry.x_center(i) - 0.5, geometry.y_center(j) - 0.5);
        const double density = 1.0 + 4.0 * std::exp(-std::pow((r - 0.35) / 0.02, 2));
        const std::size_t k = geometry.index(i, j);
        conserved.density[k] = density;
        conserved.energy[k] = 1.0 / (gas.gamma - 1.0);
      }
    }
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double area = std::numbers::pi * (0.4 * 0.4 - 0.3 * 0.3);
    const double spacing = std::sqrt(area / particles);
    for (std::size_t k = 0; k < particles; ++k) {
      const double r = std::sqrt(0.09 + unit(random) * (0.16 - 0.09));
      const double a = 2 * std::numbers::pi * unit(random);
      id.push_back(static_cast<std::int64_t>(k));
      x.push_back(0.5 + r * std::cos(a));
      y.push_back(0.5 + r * std::sin(a));
      vx.push_back(0.0);
      vy.push_back(0.0);
      rho.push_back(3.0);
      p.push_back(1.0);
      e.push_back(1.0 / (0.4 * 3.0));
      m.push_back(3.0 * spacing * spacing);
      h.push_back(1.3 * spacing);
      region.push_back(static_cast<std::int8_t>(r < 0.31 || r > 0.39 ? 1 : 2));
    }
    scene.name = "bench";
  }
  GridView grid() const { return {&geometry, &conserved, nullptr}; }
  ParticleView particles() const {
    return {x.size(),   id.data(), x.data(), y.data(), vx.data(), vy.data(),
            rho.data(), p.data(),  e.data(), m.data(), h.data(),  region.data()};
  }
};

const BlastState& state() {
  static const BlastState s(1024, 1000000);
  return s;
}

void frame_benchmark(benchmark::State& bench, ParticleColouring colouring, ParticleMode mode,
                     std::size_t particle_count) {
  const BlastState& s = state();
  RenderControls controls;
  controls.frames = true;
  controls.particles = colouring;
  controls.particle_mode = mode;
  FrameRenderer renderer(controls);
  ParticleView particles = s.particles();
  particles.count = std::min(particles.count, particle_count);
  const FrameRequest request{s.scene, s.grid(), s.gas, &particles, nullptr, 0.1, 100};
  const Frame* frame = &renderer.render(request);  // makes the context, compiles the shaders
  FrameTimings sum;
  auto add = [](PhaseSeconds& total, const PhaseSeconds& one) {
    total.field += one.field;
    total.particles += one.particles;
    total.gl += one.gl;
    total.decorations += one.decorations;
  };
  for (auto _ : bench) {
    frame = &renderer.render(request);
    benchmark::DoNotOptimize(frame->image.data());
    add(sum.wall, frame->timings.wall);
    add(sum.cpu, frame->timings.cpu);
  }
  // Means over the iterations, in ms: wall, and CPU of the whole process (all threads).
  const double per =
      1e3 / static_cast<double>(std::max<benchmark::IterationCount>(1, bench.iterations()));
  bench.counters["field_ms"] = per * sum.wall.field;
  bench.counters["particles_ms"] = per * sum.wall.particles;
  bench.counters["gl_ms"] = per * sum.wall.gl;
  bench.counters["decorations_ms"] = per * sum.wall.decorations;
  bench.counters["field_cpu_ms"] = per * sum.cpu.field;
  bench.counters["particles_cpu_ms"] = per * sum.cpu.particles;
  bench.counters["gl_cpu_ms"] = per * sum.cpu.gl;
  bench.counters["decorations_cpu_ms"] = per * sum.cpu.decorations;
  bench.SetLabel(renderer.context_description());
}

void BM_Frame1M_SplatRegion(benchmark::State& b) {
  frame_benchmark(b, ParticleColouring::region, ParticleMode::splat, 1000000);
}
void BM_Frame1M_SplatField(benchmark::State& b) {
  frame_benchmark(b, ParticleColouring::field, ParticleMode::splat, 1000000);
}
void BM_Frame1M_Points(benchmark::State& b) {
  frame_benchmark(b, ParticleColouring::region, ParticleMode::points, 1000000);
}
void BM_FrameNoParticles(benchmark::State& b) {
  frame_benchmark(b, ParticleColouring::none, ParticleMode::splat, 0);
}

void BM_PngEncode(benchmark::State& bench) {
  const BlastState& s = state();
  RenderControls controls;
  controls.frames = true;
  FrameRenderer renderer(controls);
  ParticleView particles = s.particles();
  const Frame& frame = renderer.render({s.scene, s.grid(), s.gas, &particles, nullptr, 0.1, 100});
  const PngOptions options{static_cast<int>(bench.range(0)), {{"Title", frame.title}}};
  std::size_t bytes = 0;
  for (auto _ : bench) {
    const std::string png = encode_png(frame.image, options);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  bench.counters["bytes"] = static_cast<double>(bytes);
}

BENCHMARK(BM_Frame1M_SplatRegion)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Frame1M_SplatField)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Frame1M_Points)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_FrameNoParticles)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_PngEncode)
    ->Arg(1)
    ->Arg(6)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
