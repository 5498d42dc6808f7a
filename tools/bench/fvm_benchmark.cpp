// Throughput of the unsplit CTU finite-volume step (fvm/ctu_solver.hpp): zone-updates per second
// of one CtuSolver::advance(dt) on a resolved blast, at 512^2 and 1024^2, on 1 and 2 threads.
//
// The state: ambient rho 1, p 0.01 in the unit square, a circle of radius 0.1 at p 1000, advanced
// a few steps first so that the shocks, the flattening and the fallbacks all see real work. Every
// timed iteration starts from that same state (restored outside the timing), so that the work
// per iteration is fixed and runs of different code are comparable. Default FvmParams: HLLC, MC4
// limiter, flattening and artificial viscosity on.
//
//   bench_fvm --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
//
// reports the median, min and max over the repetitions; zone_updates_per_s is a rate over wall
// time, zone_updates_per_s_per_thread the same divided by the threads, zone_updates_per_cpu_s
// the rate per second of process CPU time (all threads): on a shared machine, where a thread may
// get only part of a core, the last one still measures the cost per core.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <vector>

#include "fvm/ctu_solver.hpp"
#include "fvm/initial_conditions.hpp"
#include "run/process_cpu_time.hpp"
#include "scene/scene.hpp"

namespace {

using namespace blast;

Scene blast_scene(int cells) {
  Scene s;
  s.domain.cell_size = 1.0 / cells;
  s.ambient = {1.0, 0.0, 0.0, 0.01};
  Region charge;
  charge.shape = RegionShape::circle;
  charge.center = {0.5, 0.5};
  charge.radius = 0.1;
  charge.state = {1.0, 0.0, 0.0, 1000.0};
  s.regions.push_back(charge);
  return s;
}

/// Advances `steps` steps with the run's time control (first step 1% of CFL, growth <= 2x).
void warm_up(CtuSolver& solver, int steps) {
  double previous = 0.0;
  for (int n = 0; n < steps; ++n) {
    solver.update_primitives();
    const double cfl_dt = solver.cfl_time_step();
    const double dt = n == 0 ? solver.params().first_step_factor * cfl_dt
                             : std::min(cfl_dt, solver.params().max_dt_growth * previous);
    solver.advance(dt);
    previous = dt;
  }
}

void BM_CtuAdvance(benchmark::State& state) {
  const int cells = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  omp_set_num_threads(threads);
  const Scene scene = blast_scene(cells);
  CtuSolver solver(make_geometry(scene), scene.domain.boundary, IdealGas{scene.gamma}, scene.fvm);
  set_initial_conditions(scene, solver.geometry(), solver.conserved());
  warm_up(solver, 20);
  const ConservedFields start = solver.conserved();
  solver.update_primitives();
  const double dt = solver.cfl_time_step();

  double cpu_seconds = 0.0;  // process CPU time of the timed steps, all threads
  for (auto _ : state) {
    state.PauseTiming();
    solver.conserved() = start;
    state.ResumeTiming();
    const double cpu_before = process_cpu_seconds();
    solver.advance(dt);
    benchmark::ClobberMemory();
    cpu_seconds += process_cpu_seconds() - cpu_before;
  }
  const double zones = static_cast<double>(solver.geometry().nx) * solver.geometry().ny;
  state.counters["zone_updates_per_s"] = benchmark::Counter(
      zones * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["zone_updates_per_s_per_thread"] = benchmark::Counter(
      zones * static_cast<double>(state.iterations()) / threads, benchmark::Counter::kIsRate);
  // Per second of CPU time actually used: the cost per core, whatever else the machine runs.
  state.counters["zone_updates_per_cpu_s"] =
      zones * static_cast<double>(state.iterations()) / cpu_seconds;
  state.counters["threads"] = threads;
}

BENCHMARK(BM_CtuAdvance)
    ->ArgNames({"cells", "threads"})
    ->ArgsProduct({{512, 1024}, {1, 2}})
    ->UseRealTime()  // OpenMP threads: the main thread's CPU time would miss the others' work
    ->Unit(benchmark::kMillisecond)
    // On a shared machine the fastest repetition is the least disturbed one: report it too
    // (for times the `min` row, for the rate counters the `max` row).
    ->ComputeStatistics("min",
                        [](const std::vector<double>& v) {
                          return *std::min_element(v.begin(), v.end());
                        })
    ->ComputeStatistics("max", [](const std::vector<double>& v) {
      return *std::max_element(v.begin(), v.end());
    });

}  // namespace

BENCHMARK_MAIN();
