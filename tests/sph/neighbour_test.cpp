// The cell-list neighbour search against brute force, on random and lattice particle sets with
// variable smoothing lengths (lattice sets put many pairs exactly at the cut-off distance).
#include <algorithm>
#include <catch2/catch.hpp>
#include <random>
#include <set>
#include <vector>

#include "sph/cell_list.hpp"
#include "sph/neighbour_list.hpp"

using namespace blast::sph;

namespace {

struct PointSet {
  std::vector<double> x, y, h;
};

std::vector<std::uint32_t> brute_force(const PointSet& s, std::size_t i, double support) {
  std::vector<std::uint32_t> found;
  for (std::size_t j = 0; j < s.x.size(); ++j) {
    const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
    const double reach = support * std::max(s.h[i], s.h[j]);
    if (j != i && dx * dx + dy * dy < reach * reach) found.push_back(static_cast<std::uint32_t>(j));
  }
  return found;
}

void check_against_brute_force(const PointSet& s, std::size_t owners, double support,
                               double cell_size) {
  CellList cells;
  cells.build(s.x.data(), s.y.data(), s.x.size(), cell_size);
  NeighbourList list;
  build_neighbour_list(cells, s.x.data(), s.y.data(), s.h.data(), owners, support, list);
  REQUIRE(list.owners() == owners);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < owners; ++i) {
    std::vector<std::uint32_t> got(list.index.begin() + list.offset[i],
                                   list.index.begin() + list.offset[i + 1]);
    std::sort(got.begin(), got.end());
    const std::vector<std::uint32_t> expected = brute_force(s, i, support);
    REQUIRE(got == expected);
    pairs += got.size();
  }
  CHECK(pairs > 10 * owners);  // the sets are dense enough to test something
}

}  // namespace

TEST_CASE("neighbour lists equal brute force on random points", "[sph][neighbours]") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> position(-1.0, 2.0), spread(0.5, 1.5);
  PointSet s;
  for (int k = 0; k < 3000; ++k) {
    s.x.push_back(position(rng));
    s.y.push_back(0.5 * position(rng));
    s.h.push_back(0.03 * spread(rng));
  }
  // Cells from a fraction of the smallest support to several times the largest.
  for (double cell_size : {0.01, 0.03, 0.09, 0.5}) {
    check_against_brute_force(s, s.x.size(), 3.0, cell_size);
    check_against_brute_force(s, 1000, 2.0, cell_size);  // owners are a prefix, as real ones
  }
}

TEST_CASE("neighbour lists equal brute force on a lattice", "[sph][neighbours]") {
  PointSet s;
  const double dx = 0.1;
  for (int j = 0; j < 40; ++j) {
    for (int i = 0; i < 50; ++i) {
      s.x.push_back((i + 0.5) * dx);
      s.y.push_back((j + 0.5) * dx);
      // Smoothing lengths differing by 4x between patches, as across a shock.
      s.h.push_back(1.5 * dx * (1.0 + 3.0 * ((i / 10 + j / 10) % 2)));
    }
  }
  check_against_brute_force(s, s.x.size(), 3.0, 0.5 * 3.0 * 1.5 * dx);
  check_against_brute_force(s, s.x.size(), 2.0, 0.1);
}

TEST_CASE("a stray particle far away does not blow up the cell grid", "[sph][neighbours]") {
  PointSet s;
  for (int k = 0; k < 200; ++k) {
    s.x.push_back(0.01 * (k % 20));
    s.y.push_back(0.01 * (k / 20));
    s.h.push_back(0.015);
  }
  s.x.push_back(1e7), s.y.push_back(-1e7), s.h.push_back(0.015);
  check_against_brute_force(s, 200, 3.0, 0.02);
}
