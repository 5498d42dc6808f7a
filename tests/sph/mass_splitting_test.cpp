// Splitting heavy lattice squares (sph/mass_splitting.hpp): the split count, exact mass,
// momentum and energy of every square and of the whole lattice, the sub-lattice geometry, and
// the [sph] split_mass_ratio key's validation.
#include "sph/mass_splitting.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>
#include <set>
#include <string>

#include "run/simulation.hpp"
#include "scene/scene_parser.hpp"
#include "sph/lattice.hpp"

using namespace blast;

namespace {

// A small 1 kt-like charge: density ratio 1000/1.225 and a radius that cuts squares unevenly.
const std::string k_charge_scene = R"([scene]
name = "charge"
method = "sph"

[domain]
x = [-2.0, 2.0]
y = [-2.0, 2.0]
cell_size = 0.2
boundary = "outflow"

[ambient]
density = 1.225
pressure = 102000.0

[[region]]
shape = "circle"
center = [0.0, 0.0]
radius = 0.288
density = 1000.0
pressure = 2.11e13

[time]
end = 1e-6
)";

struct LatticeTotals {
  double mass = 0.0, momentum_x = 0.0, momentum_y = 0.0, energy = 0.0;
};

LatticeTotals totals(const sph::ParticleArrays& p) {
  LatticeTotals t;
  for (std::size_t k = 0; k < p.size(); ++k) {
    t.mass += p.mass[k];
    t.momentum_x += p.mass[k] * p.vx[k];
    t.momentum_y += p.mass[k] * p.vy[k];
    t.energy += p.mass[k] * (p.energy[k] + 0.5 * (p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k]));
  }
  return t;
}

Scene charge_scene(double ratio) {
  return parse_scene(k_charge_scene + "[sph]\nsplit_mass_ratio = " + std::to_string(ratio) + "\n",
                     "charge.toml");
}

}  // namespace

TEST_CASE("split factor: n = ceil(sqrt(m / (ratio m_ref))) above the ratio, 1 below or when off",
          "[sph][splitting]") {
  const sph::MassSplitting split{2.0, 4.0};  // m_ref = 2, ratio 4: split above m = 8
  CHECK(split.factor(2.0) == 1);
  CHECK(split.factor(8.0) == 1);     // exactly the ratio: kept
  CHECK(split.factor(8.0001) == 2);  // just above: 2 x 2 of ~2.0 m_ref
  CHECK(split.factor(32.0) == 2);    // exactly 4 ratio m_ref: 2 x 2 of the ratio itself
  CHECK(split.factor(32.001) == 3);
  CHECK(split.factor(2.0 * 816.3) == 15);                // the 1 kt charge: ceil(sqrt(204.1)) = 15
  CHECK(sph::MassSplitting{2.0, 0.0}.factor(1e9) == 1);  // 0: never split
  // 256 per axis at most: beyond, a clear error instead of billions of particles.
  CHECK(sph::MassSplitting{1.0, 1.0}.factor(256.0 * 256.0) == 256);
  CHECK_THROWS_WITH(sph::MassSplitting({1.0, 1.0}).factor(1e9),
                    Catch::Contains("split_mass_ratio") && Catch::Contains("256 x 256"));
  // After the split no particle is heavier than the ratio allows.
  for (double mass : {9.0, 50.0, 333.0, 1632.6, 1e5}) {
    const int n = split.factor(mass);
    CHECK(mass / (n * n) <= 4.0 * 2.0 * (1.0 + 1e-12));
    CHECK(mass / ((n - 1.0) * (n - 1.0)) > 4.0 * 2.0);  // and n is the smallest such
  }
}

TEST_CASE("a split square keeps its mass, momentum and energy on a centred sub-lattice",
          "[sph][splitting]") {
  const IdealGas gas{1.4};
  const sph::LatticeSquare square{0.3,
                                  -0.1,
                                  0.2,
                                  Primitive{500.0, 3.0, -4.0, 1e12},
                                  static_cast<std::int8_t>(ParticleRegion::active),
                                  1.5};
  const double m_ref = 1.225 * 0.2 * 0.2;
  sph::ParticleArrays p;
  std::int64_t next_id = 10;
  const int laid = sph::append_lattice_square(p, square, gas, {m_ref, 4.0}, next_id);
  const int n = static_cast<int>(std::ceil(std::sqrt(500.0 / 1.225 / 4.0)));  // 11
  REQUIRE(laid == n * n);
  REQUIRE(p.size() == static_cast<std::size_t>(laid));
  CHECK(next_id == 10 + laid);
  const LatticeTotals t = totals(p);
  const double mass = 500.0 * 0.04;
  CHECK(t.mass == Approx(mass).epsilon(1e-14));
  CHECK(t.momentum_x == Approx(3.0 * mass).epsilon(1e-14));
  CHECK(t.momentum_y == Approx(-4.0 * mass).epsilon(1e-14));
  CHECK(t.energy == Approx(mass * (1e12 / (0.4 * 500.0) + 12.5)).epsilon(1e-14));
  double cx = 0.0, cy = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    INFO(k);
    CHECK(p.id[k] == 10 + static_cast<std::int64_t>(k));
    CHECK(p.mass[k] == Approx(mass / (n * n)).epsilon(1e-15));
    CHECK(p.h[k] == Approx(1.5 * 0.2 / n).epsilon(1e-15));
    CHECK(p.density[k] == 500.0);
    CHECK(std::abs(p.x[k] - 0.3) < 0.1);  // inside the square
    CHECK(std::abs(p.y[k] + 0.1) < 0.1);
    cx += p.x[k], cy += p.y[k];
  }
  CHECK(cx / laid == Approx(0.3).epsilon(1e-13));
  CHECK(cy / laid == Approx(-0.1).epsilon(1e-13));
  // Row by row: neighbours in x are one sub-spacing apart.
  CHECK(p.x[1] - p.x[0] == Approx(0.2 / n).epsilon(1e-12));
  CHECK(p.y[static_cast<std::size_t>(n)] - p.y[0] == Approx(0.2 / n).epsilon(1e-12));

  // A light square stays one particle at the centre, bit for bit.
  sph::ParticleArrays q;
  CHECK(sph::append_lattice_square(q, {0.3, -0.1, 0.2, Primitive{1.225, 0.0, 0.0, 1e5}, 0, 1.5},
                                   gas, {m_ref, 4.0}, next_id) == 1);
  CHECK(q.x[0] == 0.3);
  CHECK(q.y[0] == -0.1);
  CHECK(q.mass[0] == 1.225 * 0.2 * 0.2);
}

TEST_CASE("the split charge lattice holds the unsplit lattice's totals, with bounded masses",
          "[sph][splitting]") {
  const sph::ParticleArrays whole = sph::make_lattice(charge_scene(0.0));
  const sph::ParticleArrays split = sph::make_lattice(charge_scene(4.0));
  const LatticeTotals a = totals(whole), b = totals(split);
  CHECK(b.mass == Approx(a.mass).epsilon(1e-13));
  CHECK(b.energy == Approx(a.energy).epsilon(1e-13));
  CHECK(b.momentum_x == 0.0);
  CHECK(b.momentum_y == 0.0);

  const double m_ref = 1.225 * 0.04;
  const auto [lightest, heaviest] = std::minmax_element(split.mass.begin(), split.mass.end());
  CHECK(*lightest == Approx(m_ref).epsilon(1e-12));
  CHECK(*heaviest <= 4.0 * m_ref * (1.0 + 1e-12));
  // Unsplit, the charge's full squares are 816 times the air's.
  CHECK(*std::max_element(whole.mass.begin(), whole.mass.end()) / m_ref ==
        Approx(1000.0 / 1.225).epsilon(1e-12));
  // The four full squares alone become 4 x 15^2 particles; the part-filled ones add more.
  CHECK(split.size() >= whole.size() - 4 + 4 * 225);

  // Ids: 0 .. N-1, each once, in the order laid.
  for (std::size_t k = 0; k < split.size(); ++k) REQUIRE(split.id[k] == static_cast<long>(k));
}

TEST_CASE("[sph] split_mass_ratio: 0 or at least 1", "[sph][splitting][scene]") {
  CHECK(charge_scene(1.0).sph.split_mass_ratio == 1.0);
  CHECK(charge_scene(0.0).sph.split_mass_ratio == 0.0);
  CHECK_THROWS_WITH(charge_scene(0.5), Catch::Contains("charge.toml") &&
                                           Catch::Contains("split_mass_ratio") &&
                                           Catch::Contains("at least 1"));
  CHECK_THROWS_WITH(charge_scene(-1.0), Catch::Contains("split_mass_ratio"));
}
