// Flagging and the coupling regions of the hybrid (paper Fig. 3).
#include "hybrid/flagging.hpp"

#include <catch2/catch.hpp>
#include <random>

#include "hybrid/coupling_regions.hpp"
#include "run/simulation.hpp"

using namespace blast;
using namespace blast::hybrid;

namespace {

/// Where cell index k along an axis of `count` cells stands for across the sides: periodic wraps,
/// a mirror reflects (-1 -> 0), an outflow side has nothing there (-1).
int side_index(int k, int count, bool periodic, bool mirror_low, bool mirror_high) {
  if (k >= 0 && k < count) return k;
  if (periodic) return (k % count + count) % count;
  if (k < 0) return mirror_low ? -1 - k : -1;
  return mirror_high ? 2 * count - 1 - k : -1;
}

/// Brute force of the closing's erosion: a cell stays if every cell of its square, seen across
/// the sides, is in the set (nothing beyond an outflow side is).
std::vector<std::uint8_t> erode_brute(const std::vector<std::uint8_t>& set, int nx, int ny, int w,
                                      const GridSides& s) {
  std::vector<std::uint8_t> out(set.size(), 0);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      bool all = true;
      for (int b = j - w; b <= j + w && all; ++b) {
        for (int a = i - w; a <= i + w && all; ++a) {
          const int ia = side_index(a, nx, s.periodic_x, s.reflect_x_low, s.reflect_x_high);
          const int jb = side_index(b, ny, s.periodic_y, s.reflect_y_low, s.reflect_y_high);
          all = ia >= 0 && jb >= 0 && set[static_cast<std::size_t>(jb) * nx + ia];
        }
      }
      out[static_cast<std::size_t>(j) * nx + i] = all ? 1 : 0;
    }
  }
  return out;
}

/// Brute force of the dilation: 1 where some flagged cell is within the square neighbourhood of
/// half-width w, seen across the sides (periodic wraps; mirrors add nothing, see dilate()).
std::vector<std::uint8_t> dilate_brute(const std::vector<std::uint8_t>& f, int nx, int ny, int w,
                                       const GridSides& s = {}) {
  std::vector<std::uint8_t> out(f.size(), 0);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      for (int b = j - w; b <= j + w; ++b) {
        for (int a = i - w; a <= i + w; ++a) {
          const int ia = side_index(a, nx, s.periodic_x, s.reflect_x_low, s.reflect_x_high);
          const int jb = side_index(b, ny, s.periodic_y, s.reflect_y_low, s.reflect_y_high);
          if (ia >= 0 && jb >= 0 && f[static_cast<std::size_t>(jb) * nx + ia]) {
            out[static_cast<std::size_t>(j) * nx + i] = 1;
          }
        }
      }
    }
  }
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

TEST_CASE("dilation and erosion equal brute force across periodic, mirror and outflow sides",
          "[hybrid]") {
  std::mt19937 rng(11);
  std::bernoulli_distribution set_cell(0.85), flag_cell(0.03);
  for (int sides_code = 0; sides_code < 16; ++sides_code) {
    GridSides s;
    s.periodic_x = sides_code & 1;
    s.periodic_y = sides_code & 2;
    s.reflect_x_low = !s.periodic_x && (sides_code & 4);
    s.reflect_y_high = !s.periodic_y && (sides_code & 8);
    for (int w : {1, 2, 4, 7}) {
      for (const auto& [nx, ny] : {std::pair{31, 17}, std::pair{40, 4}}) {
        std::vector<std::uint8_t> set(static_cast<std::size_t>(nx) * ny), flags(set.size());
        for (auto& v : set) v = set_cell(rng) ? 1 : 0;
        for (auto& v : flags) v = flag_cell(rng) ? 1 : 0;
        INFO("sides " << sides_code << ", width " << w << ", " << nx << " x " << ny);
        REQUIRE(erode(set, nx, ny, w, s) == erode_brute(set, nx, ny, w, s));
        REQUIRE(dilate(flags, nx, ny, w, s) == dilate_brute(flags, nx, ny, w, s));
      }
    }
  }
}

// The gap between two active patches of a shock tube four cells high and periodic across (as
// Sod's rarefaction tail and contact): the closing fills it. When the erosion took every side
// as outflow, each cell of the strip was near a side and no gap was ever closed; hybrid Sod's
// L1 was 7.7e-3, with the frozen rings between the patches, and 3.5e-3 after the fix (3.3e-3
// since the particles keep their places from step to step).
TEST_CASE("gap fill closes gaps along a thin periodic strip, not towards an outflow end",
          "[hybrid]") {
  const int nx = 60, ny = 4;
  std::vector<std::uint8_t> flags(static_cast<std::size_t>(nx) * ny, 0);
  for (int j = 0; j < ny; ++j) {
    flags[static_cast<std::size_t>(j) * nx + 20] = 1;
    flags[static_cast<std::size_t>(j) * nx + 30] = 1;  // 10 - 1 cells apart, 5 after dilation
    flags[static_cast<std::size_t>(j) * nx + 55] = 1;  // 4 cells from the outflow end at 59
  }
  GridSides strip;
  strip.periodic_y = true;
  const auto closed = coupling_regions(flags, nx, ny, 2, 2, 4, strip);
  const auto walls = coupling_regions(flags, nx, ny, 2, 2, 4, GridSides{});
  for (int j = 0; j < ny; ++j) {
    for (int i = 23; i <= 27; ++i) {
      CHECK(closed[static_cast<std::size_t>(j) * nx + i] ==
            static_cast<std::int8_t>(CellRegion::sph_active));
      // With the strip's sides taken as outflow the gap stays (boundary rings and, in the
      // middle, an FVM cell): what this used to do.
      CHECK(walls[static_cast<std::size_t>(j) * nx + i] !=
            static_cast<std::int8_t>(CellRegion::sph_active));
    }
    // Active 53..57 from the flag; the last cell, 2 from the active set, is boundary, not filled.
    CHECK(closed[static_cast<std::size_t>(j) * nx + 59] ==
          static_cast<std::int8_t>(CellRegion::sph_boundary));
  }
}

// A quadrant run's blast: the ring of flags around the centre at the corner the two mirror
// walls bound. Across the mirrors the ring is whole and the closing fills its inside, as it
// would in the full domain; with the walls taken as outflow the inside stayed a hole.
TEST_CASE("gap fill closes a hole that mirror walls bound", "[hybrid]") {
  const int nx = 20, ny = 20;
  std::vector<std::uint8_t> flags(static_cast<std::size_t>(nx) * ny, 0);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double r = std::hypot(i + 0.5, j + 0.5);
      if (r > 7.0 && r < 8.0) flags[static_cast<std::size_t>(j) * nx + i] = 1;
    }
  }
  GridSides quadrant;
  quadrant.reflect_x_low = quadrant.reflect_y_low = true;
  const auto mirrored = coupling_regions(flags, nx, ny, 1, 1, 4, quadrant);
  const auto open = coupling_regions(flags, nx, ny, 1, 1, 4, GridSides{});
  CHECK(mirrored[0] == static_cast<std::int8_t>(CellRegion::sph_active));
  CHECK(open[0] == static_cast<std::int8_t>(CellRegion::fvm_only));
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
