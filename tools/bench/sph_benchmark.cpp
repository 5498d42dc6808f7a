// bench_sph: particle-updates per second of one full GSPH step (gradients, pair forces with the
// exact Riemann solver, update, walls, sort, ghosts, pilot density and h, neighbour lists,
// summation density, EOS) on a periodic box of 100k and 1M particles, 1 and 2 threads.
// The gas is perturbed (velocities +-5% of c, energies +-10%, seeded) so that every pair solves
// a real Riemann problem; a uniform gas would take the solver's shortcut and flatter the figure.
//   bench_sph --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
// The timed steps follow one untimed step (see step()).
// Counters: particle_updates (items/s, wall clock), per_cpu_s (particle-updates per CPU-second
// of all threads: the figure to quote on a shared machine), and the share of each stage.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <random>

#include "run/process_cpu_time.hpp"
#include "run/simulation.hpp"
#include "sph/gsph_solver.hpp"
#include "sph/lattice.hpp"
#include "sph/sph_simulation.hpp"

namespace {

using namespace blast;

sph::GsphSolver make_box(int side, RiemannSolverKind riemann) {
  Scene scene;
  scene.method = Method::sph;
  scene.domain.cell_size = 1.0 / side;
  scene.domain.boundary = {BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic,
                           BoundaryKind::periodic};
  scene.ambient = {1.0, 0.0, 0.0, 1.0};
  scene.sph.riemann = riemann;
  sph::ParticleArrays particles = sph::make_lattice(scene);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double c = std::sqrt(1.4);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    particles.vx[i] = 0.05 * c * u(rng);
    particles.vy[i] = 0.05 * c * u(rng);
    particles.energy[i] *= 1.0 + 0.1 * u(rng);
  }
  return sph::GsphSolver(std::move(particles), sph_box(scene), IdealGas{1.4}, scene.sph);
}

void step(benchmark::State& state, RiemannSolverKind riemann) {
  const int side = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  omp_set_num_threads(threads);
  sph::GsphSolver solver = make_box(side, riemann);
  const double dt = solver.stable_time_step();
  // One untimed step first: it grows the step's scratch arrays (pair buffers, lists, Riemann
  // batches) to their size, so that the timed steps measure what every later step of a run
  // costs, not the first touch of fresh pages.
  solver.advance(dt);
  const sph::StageTimes before = solver.stage_times();
  const long steps_before = solver.counters().steps;
  const long pairs_before = solver.counters().pairs;
  const double cpu_start = process_cpu_seconds();
  for (auto _ : state) solver.advance(dt);
  const double cpu = process_cpu_seconds() - cpu_start;
  const sph::StageTimes& t = solver.stage_times();
  const double total = t.total() - before.total();
  const double n = static_cast<double>(side) * side;
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
  state.counters["per_core"] =
      benchmark::Counter(state.iterations() * n / threads, benchmark::Counter::kIsRate);
  // Per CPU-second of the whole process (all threads): on a shared machine the wall-clock rate
  // mostly measures the other jobs.
  state.counters["per_cpu_s"] = state.iterations() * n / cpu;
  auto share = [&](double now, double then) { return (now - then) / total; };
  state.counters["forces"] = share(t.forces, before.forces);
  state.counters["pilot_h"] = share(t.smoothing_length, before.smoothing_length);
  state.counters["lists"] = share(t.neighbours, before.neighbours);
  state.counters["density"] = share(t.density, before.density);
  state.counters["gradients"] = share(t.gradients, before.gradients);
  state.counters["other"] = share(t.walls_and_sort + t.ghosts + t.update,
                                  before.walls_and_sort + before.ghosts + before.update);
  state.counters["pairs_per_particle"] =
      static_cast<double>(solver.counters().pairs - pairs_before) /
      (n * static_cast<double>(solver.counters().steps - steps_before));
}

void exact_step(benchmark::State& state) {
  step(state, RiemannSolverKind::exact);
}
void hllc_step(benchmark::State& state) {
  step(state, RiemannSolverKind::hllc);
}

// side 317 ~ 100k particles, 1000 = 1M.
BENCHMARK(exact_step)
    ->ArgsProduct({{317, 1000}, {1, 2}})
    ->ArgNames({"side", "threads"})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(2);
BENCHMARK(hllc_step)
    ->ArgsProduct({{317}, {1, 2}})
    ->ArgNames({"side", "threads"})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
