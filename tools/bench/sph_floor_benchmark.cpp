// bench_sph's floors: the two operations every GSPH step repeats most, each timed alone on data
// that sits in cache, in the best case for them. They bound what a whole step can reach:
//   kernel_sum_floor    Gaussian kernel weights summed over one contiguous array of candidates,
//                       all inside the support (no cut-off wasted, no neighbour search, no
//                       gathers): kernel evaluations per CPU-second on one thread.
//   pair_riemann_floor  exact pair Riemann problems (sph/pair_riemann.hpp, the batch the pair
//                       loop solves) drawn as bench_sph's perturbed gas draws them: problems
//                       per CPU-second on one thread.
// A step of the scheme as specified (Myers et al. 2024 Eqs. 13-20; PySPH's GSPH) evaluates the
// kernel at least once per neighbour within the pilot support 6h (pi 9^2 = 254 on a lattice at
// h = 1.5 spacings), once per neighbour of the summation density and of the gradients (pi 4.5^2
// = 64 each) and twice per pair in the forces (2 x 34), about 450 in all, and solves one Riemann
// problem per pair (34). So a step costs at least 450 / kernel rate + 34 / Riemann rate, before
// neighbour lists, reconstruction, the sums and the update: the `ceiling` counter reports the
// particle-updates per second that this leaves, with the counts above.
//   bench_sph --benchmark_filter=floor
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "run/process_cpu_time.hpp"
#include "sph/kernels.hpp"
#include "sph/pair_riemann.hpp"

namespace {

using namespace blast;

// The counts of a bench_sph step (see above); pairs per particle is what bench_sph measures.
constexpr double kKernelEvaluationsPerStep = 254.0 + 64.0 + 64.0 + 2.0 * 33.8;
constexpr double kPairsPerStep = 33.8;

/// Kernel evaluations per CPU-second, as kernel_sum_floor (registered first) measured them: the
/// Riemann benchmark's ceiling counter needs both rates.
double kernel_rate = 0.0;

void kernel_sum_floor(benchmark::State& state) {
  // 4096 candidates (64 kB of coordinates) uniform in the disc of the support 3h, h = 1.
  constexpr int kCandidates = 4096;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> x, y;
  while (static_cast<int>(x.size()) < kCandidates) {
    const double a = 3.0 * u(rng), b = 3.0 * u(rng);
    if (a * a + b * b < 9.0) x.push_back(a), y.push_back(b);
  }
  const double* cx = x.data();
  const double* cy = y.data();
  constexpr double inv_h = 1.0;
  long evaluations = 0;
  const double start = process_cpu_seconds();
  for (auto _ : state) {
    double total = 0.0;
    for (int centre = 0; centre < 64; ++centre) {
      const double xi = 1e-3 * centre, yi = -1e-3 * centre;
      double sum = 0.0;
#pragma omp simd reduction(+ : sum)
      for (int k = 0; k < kCandidates; ++k) {
        const double dx = cx[k] - xi, dy = cy[k] - yi;
        sum += sph::GaussianKernel::weight(dx * dx + dy * dy, inv_h);
      }
      total += sum;
    }
    benchmark::DoNotOptimize(total);
    evaluations += 64L * kCandidates;
  }
  kernel_rate = static_cast<double>(evaluations) / (process_cpu_seconds() - start);
  state.counters["evaluations_per_cpu_s"] = kernel_rate;
}

void pair_riemann_floor(benchmark::State& state) {
  // bench_sph's gas: density 1, pressure 1 +- 10 %, velocities +- 5 % of c, gamma 1.4.
  constexpr std::size_t kProblems = 4096;
  const sph::GammaConstants gas(1.4);
  const double c = std::sqrt(1.4);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  sph::PairRiemannBatch batch;
  batch.resize(kProblems);
  const sph::PairRiemannBatch::Problems problems = batch.problems();
  for (std::size_t k = 0; k < kProblems; ++k) {
    problems.rho_l[k] = 1.0, problems.rho_r[k] = 1.0;
    problems.p_l[k] = 1.0 + 0.1 * u(rng);
    problems.p_r[k] = 1.0 + 0.1 * u(rng);
    problems.u_l[k] = 0.05 * c * u(rng);
    problems.u_r[k] = 0.05 * c * u(rng);
  }
  long solved = 0;
  const double start = process_cpu_seconds();
  for (auto _ : state) {
    batch.solve(gas);
    benchmark::DoNotOptimize(batch.star(kProblems - 1).pressure);
    solved += static_cast<long>(kProblems);
  }
  const double riemann_rate = static_cast<double>(solved) / (process_cpu_seconds() - start);
  state.counters["problems_per_cpu_s"] = riemann_rate;
  if (kernel_rate > 0.0) {  // not when a filter left kernel_sum_floor out
    state.counters["ceiling"] =
        1.0 / (kKernelEvaluationsPerStep / kernel_rate + kPairsPerStep / riemann_rate);
  }
}

BENCHMARK(kernel_sum_floor)->Unit(benchmark::kMicrosecond)->MinTime(1.0);
BENCHMARK(pair_riemann_floor)->Unit(benchmark::kMicrosecond)->MinTime(1.0);

}  // namespace
