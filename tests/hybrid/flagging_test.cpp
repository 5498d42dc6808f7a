// Flagging and the coupling regions of the hybrid (paper Fig. 3).
#include "hybrid/flagging.hpp"

#include <catch2/catch.hpp>
#include <random>

#include "hybrid/coupling_regions.hpp"
#include "run/simulation.hpp"

using namespace blast;
using namespace blast::hybrid;

namespace {

/// Brute force: 1 where some flagged cell is within the square neighbourhood of half-width w.
std::vector<std::uint8_t> dilate_brute(const std::vector<std::uint8_t>& f, int nx, int ny, int w) {
  std::vector<std::uint8_t> out(f.size(), 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      for (int b = std::max(0, j - w); b <= std::min(ny - 1, j + w); ++b)
        for (int a = std::max(0, i - w); a <= std::min(nx - 1, i + w); ++a)
          if (f[static_cast<std::size_t>(b) * nx + a])
            out[static_cast<std::size_t>(j) * nx + i] = 1;
  return out;
}

PrimitiveFields step_field(const GridGeometry& g, double scale) {
  PrimitiveFields q;
  q.resize(g.size());
  for (int j = -g.ghost_cells; j < g.ny + g.ghost_cells; ++j) {
    for (int i = -g.ghost_cells; i < g.nx + g.ghost_cells; ++i) {
      const std::size_t k = g.index(i, j);
      q.density[k] = scale * (i < 10 ? 4.0 : 1.0);
      q.pressure[k] = scale;
    }
  }
  return q;
}

}  // namespace

TEST_CASE("dilation equals the brute-force square neighbourhood", "[hybrid]") {
  std::mt19937 rng(5);
  for (int w : {0, 1, 2, 3, 8, 40}) {
    const int nx = 37, ny = 23;
    std::vector<std::uint8_t> flags(static_cast<std::size_t>(nx) * ny, 0);
    std::bernoulli_distribution flagged(0.02);
    for (auto& f : flags) f = flagged(rng) ? 1 : 0;
    REQUIRE(dilate(flags, nx, ny, w) == dilate_brute(flags, nx, ny, w));
  }
  // A single isolated flag survives any width.
  std::vector<std::uint8_t> one(100, 0);
  one[55] = 1;
  CHECK(dilate(one, 10, 10, 30) == std::vector<std::uint8_t>(100, 1));
}

TEST_CASE("regions: active ring around the flags, boundary ring around that", "[hybrid]") {
  const int nx = 21, ny = 21;
  std::vector<std::uint8_t> flags(static_cast<std::size_t>(nx) * ny, 0);
  flags[10 * nx + 10] = 1;
  const auto region = coupling_regions(flags, nx, ny, 2, 3);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int distance = std::max(std::abs(i - 10), std::abs(j - 10));
      const auto expected = distance <= 2   ? CellRegion::sph_active
                            : distance <= 5 ? CellRegion::sph_boundary
                                            : CellRegion::fvm_only;
      REQUIRE(region[static_cast<std::size_t>(j) * nx + i] == static_cast<std::int8_t>(expected));
    }
  }
}

TEST_CASE("a density step is flagged only next to it, normalised flags ignore units", "[hybrid]") {
  GridGeometry g;
  g.nx = 20;
  g.ny = 6;
  g.dx = g.dy = 0.1;
  FlagCriteria normalised;
  // |grad rho| dx / rho = 1.5 / 4 = 0.375 on the dense side, 1.5 / 1 on the light side.
  normalised.threshold = {0.3, 0.3, 0.3, 0.3};
  normalised.reference = {1e-3, 1e-3, 1e-3, 1e-3};
  for (double scale : {1.0, 1000.0}) {
    const auto flags = flag_cells(g, step_field(g, scale), normalised);
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        // The jump sits between cells 9 and 10: only they see it in a central difference.
        REQUIRE(flags[static_cast<std::size_t>(j) * g.nx + i] == ((i == 9 || i == 10) ? 1 : 0));
      }
    }
  }
  // Absolute thresholds depend on the units: |grad rho| = 3 / 0.2 = 15 (x scale).
  FlagCriteria absolute;
  absolute.mode = ThresholdMode::absolute;
  absolute.threshold = {24.0, 24.0, 24.0, 24.0};
  const auto small = flag_cells(g, step_field(g, 1.0), absolute);
  const auto large = flag_cells(g, step_field(g, 1000.0), absolute);
  CHECK(std::count(small.begin(), small.end(), 1) == 0);
  CHECK(std::count(large.begin(), large.end(), 1) == 2 * g.ny);
}

TEST_CASE("flag_expanding = false keeps flags where the flow compresses or rests, drops them "
          "where it expands",
          "[hybrid]") {
  GridGeometry g;
  g.nx = 20;
  g.ny = 6;
  g.dx = g.dy = 0.1;
  FlagCriteria criteria;
  criteria.threshold = {0.3, 0.3, 0.3, 0.3};
  criteria.reference = {1e-3, 1e-3, 1e-3, 1e-3};
  criteria.flag_expanding = false;
  // The density step with u = -/+ 0.01 x (too gentle to be flagged itself: |du/dx| dx / c =
  // 0.001 / 0.5): converging onto the step (a shock), diverging from it (a rarefied interior).
  for (const double slope : {-0.01, 0.0, 0.01}) {
    PrimitiveFields q = step_field(g, 1.0);
    for (int j = -g.ghost_cells; j < g.ny + g.ghost_cells; ++j) {
      for (int i = -g.ghost_cells; i < g.nx + g.ghost_cells; ++i) {
        q.velocity_x[g.index(i, j)] = slope * (i - 9.5);
      }
    }
    const auto flags = flag_cells(g, q, criteria);
    const long expected = slope > 0.0 ? 0 : 2 * g.ny;  // cells 9 and 10 of every row
    CHECK(std::count(flags.begin(), flags.end(), 1) == expected);
    criteria.flag_expanding = true;
    const auto all = flag_cells(g, q, criteria);
    CHECK(std::count(all.begin(), all.end(), 1) == 2 * g.ny);
    criteria.flag_expanding = false;
  }
}
