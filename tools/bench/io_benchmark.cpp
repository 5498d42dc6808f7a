// Write and read throughput of the HDF5 state files (io/state_writer.hpp, io/state_reader.hpp)
// for issue 6's sizes: a 1024^2 grid (4 conserved fields + region) and 1M particles, each alone
// and together, uncompressed and with shuffle + gzip-1, and the cost of the per-chunk Fletcher-32
// checksums. Each iteration writes a complete file (temporary name, rename) and closes it; the
// data lands in the page cache (no fsync), which is what a run pays.
//
//   bench_io --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// reports the median, mean and spread; MB_per_s is the file size over wall time, file_MB the
// size on disk. Files go to $BLAST_BENCH_DIR, else the system's temporary folder.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <vector>

#include "io/state_reader.hpp"
#include "io/state_writer.hpp"

namespace {

using namespace blast;
namespace fs = std::filesystem;

fs::path bench_dir() {
  const char* dir = std::getenv("BLAST_BENCH_DIR");
  fs::path path = dir ? fs::path(dir) : fs::temp_directory_path() / "blast-bench-io";
  fs::create_directories(path);
  return path;
}

/// A 1024^2 grid with 4 ghost cells holding a smooth blast-like field (compressible like a real
/// state, not like zeros or noise).
struct Grid {
  GridGeometry geometry;
  ConservedFields conserved;
  Grid() {
    geometry.nx = geometry.ny = 1024;
    geometry.dx = geometry.dy = 1.0 / 1024;
    conserved.resize(geometry.size());
    for (int j = 0; j < geometry.ny; ++j) {
      for (int i = 0; i < geometry.nx; ++i) {
        const double x = geometry.x_center(i) - 0.5, y = geometry.y_center(j) - 0.5;
        const double r = std::sqrt(x * x + y * y);
        const std::size_t k = geometry.index(i, j);
        const double shell = std::exp(-400.0 * (r - 0.3) * (r - 0.3));
        conserved.density[k] = 1.0 + 3.0 * shell;
        conserved.momentum_x[k] = shell * x / (r + 1e-12);
        conserved.momentum_y[k] = shell * y / (r + 1e-12);
        conserved.energy[k] = 2.5 + 10.0 * shell + 1e-3 * std::sin(40.0 * x);
      }
    }
  }
};

/// 1M particles in a ring, values from a fixed random sequence.
struct Particles {
  std::vector<std::int64_t> id;
  std::vector<double> x, y, vx, vy, rho, p, e, m, h;
  std::vector<std::int8_t> region;
  explicit Particles(std::size_t n) {
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::size_t k = 0; k < n; ++k) {
      const double angle = 6.283185307179586 * u(random), radius = 0.28 + 0.04 * u(random);
      id.push_back(static_cast<std::int64_t>(k));
      x.push_back(0.5 + radius * std::cos(angle));
      y.push_back(0.5 + radius * std::sin(angle));
      vx.push_back(std::cos(angle) * u(random));
      vy.push_back(std::sin(angle) * u(random));
      rho.push_back(1.0 + 3.0 * u(random));
      p.push_back(1.0 + u(random));
      e.push_back(2.5 * u(random));
      m.push_back(1e-6);
      h.push_back(1.5e-3);
      region.push_back(static_cast<std::int8_t>(2));
    }
  }
  ParticleView view() const {
    return {id.size(),  id.data(), x.data(), y.data(), vx.data(), vy.data(),
            rho.data(), p.data(),  e.data(), m.data(), h.data(),  region.data()};
  }
};

const Grid& grid() {
  static const Grid g;
  return g;
}
const Particles& particles() {
  static const Particles p(1'000'000);
  return p;
}

enum Parts { grid_only = 1, particles_only = 2, both = 3 };

StateRecord record(int parts) {
  StateRecord r;
  r.metadata.scene_name = "bench";
  r.metadata.scene_text = "[scene]\nname = \"bench\"\n";
  if (parts & grid_only) r.grid = GridView{&grid().geometry, &grid().conserved, nullptr};
  if (parts & particles_only) r.particles = particles().view();
  return r;
}

void write_state(benchmark::State& state) {
  const int parts = static_cast<int>(state.range(0));
  const StateWriteOptions options{static_cast<int>(state.range(1)), false, state.range(2) != 0};
  const StateRecord r = record(parts);
  const fs::path path = bench_dir() / "bench_write.h5";
  for (auto _ : state) write_state_file(path, r, options);
  const double bytes = static_cast<double>(fs::file_size(path));
  state.counters["file_MB"] = bytes / 1e6;
  state.counters["MB_per_s"] =
      benchmark::Counter(bytes / 1e6, benchmark::Counter::kIsIterationInvariantRate);
}

void read_state(benchmark::State& state) {
  const int parts = static_cast<int>(state.range(0));
  const fs::path path = bench_dir() / ("bench_read_" + std::to_string(parts) + "_" +
                                       std::to_string(state.range(1)) + ".h5");
  write_state_file(path, record(parts), {static_cast<int>(state.range(1)), false, true});
  for (auto _ : state) benchmark::DoNotOptimize(read_state_file(path));
  const double bytes = static_cast<double>(fs::file_size(path));
  state.counters["file_MB"] = bytes / 1e6;
  state.counters["MB_per_s"] =
      benchmark::Counter(bytes / 1e6, benchmark::Counter::kIsIterationInvariantRate);
}

// Arguments: parts (1 grid, 2 particles, 3 both), gzip level, checksum.
BENCHMARK(write_state)
    ->ArgNames({"parts", "gzip", "checksum"})
    ->Args({grid_only, 0, 1})
    ->Args({grid_only, 0, 0})
    ->Args({grid_only, 1, 1})
    ->Args({particles_only, 0, 1})
    ->Args({particles_only, 1, 1})
    ->Args({both, 0, 1})
    ->Args({both, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(read_state)
    ->ArgNames({"parts", "gzip"})
    ->Args({grid_only, 0})
    ->Args({both, 0})
    ->Args({both, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
