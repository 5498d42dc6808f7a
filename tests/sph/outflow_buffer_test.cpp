// The stand-alone SPH's zero-gradient outflow buffer (sph/outflow_buffer.hpp): the buffer takes
// the state of the gas leaving next to it, bin by bin, and nothing else; a uniform flow leaves
// through it undisturbed (and through the paper's frozen particles it does not).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "run/simulation.hpp"
#include "sph/outflow_buffer.hpp"
#include "sph_test_util.hpp"

using namespace blast;
using namespace blast::sph;

namespace {

constexpr auto kFrozen = static_cast<std::int8_t>(ParticleRegion::boundary);
constexpr auto kActive = static_cast<std::int8_t>(ParticleRegion::active);

/// Appends one particle of unit volume and h = 0.1.
std::size_t add(ParticleArrays& p, std::int8_t region, double x, double y, double density,
                double vx, double pressure) {
  const std::size_t k = p.size();
  p.resize(k + 1);
  p.id[k] = static_cast<std::int64_t>(k);
  p.region[k] = region;
  p.x[k] = x, p.y[k] = y, p.vx[k] = vx, p.vy[k] = 0.0;
  p.density[k] = density, p.mass[k] = density * 1.0, p.pressure[k] = pressure;
  p.energy[k] = pressure / (0.4 * density);
  p.sound_speed[k] = std::sqrt(1.4 * pressure / density);
  p.h[k] = 0.1;
  return k;
}

Box unit_box(BoundaryKind x_high, BoundaryKind y_sides) {
  Box box;
  box.kind = {BoundaryKind::reflect, x_high, y_sides, y_sides};
  return box;
}

}  // namespace

TEST_CASE("distance_beyond_outflow and moves_out see only the outflow sides", "[unit][sph]") {
  const Box box = unit_box(BoundaryKind::outflow, BoundaryKind::periodic);  // x in [0, 1]
  CHECK(distance_beyond_outflow(box, 0.5, 0.5) == 0.0);
  CHECK(distance_beyond_outflow(box, 1.25, 0.5) == Approx(0.25));
  CHECK(distance_beyond_outflow(box, -0.25, 0.5) == 0.0);  // the reflecting side
  CHECK(distance_beyond_outflow(box, 0.5, 1.5) == 0.0);    // a periodic side
  CHECK(moves_out(box, 1.1, 0.5, 0.3, 0.0));
  CHECK_FALSE(moves_out(box, 1.1, 0.5, -0.3, 0.0));  // streams in: stays
  CHECK_FALSE(moves_out(box, 0.9, 0.5, 0.3, 0.0));   // inside
}

TEST_CASE("the outflow buffer takes the leaving gas's state bin by bin, and only there",
          "[unit][sph]") {
  const Box box = unit_box(BoundaryKind::outflow, BoundaryKind::periodic);
  const IdealGas gas{1.4};
  ParticleArrays p;
  // Bins along x = 1 are 2 h = 0.2 wide from y = 0. Bin [0, 0.2): gas leaving at Mach ~0.8,
  // two particles within h of the side (their mean is the buffer's state), one deeper (ignored).
  add(p, kActive, 0.95, 0.05, 2.0, 1.0, 1.0);
  add(p, kActive, 0.97, 0.15, 4.0, 2.0, 3.0);
  add(p, kActive, 0.85, 0.10, 100.0, 0.0, 100.0);
  const std::size_t leaving = add(p, kFrozen, 1.05, 0.10, 1.0, 0.0, 1.0);
  // Bin [0.4, 0.6): gas streaming in at Mach ~1: its buffer stays as it is.
  add(p, kActive, 0.95, 0.50, 1.0, -1.2, 1.0);
  const std::size_t inflow = add(p, kFrozen, 1.05, 0.50, 1.0, 0.0, 1.0);
  // Bin [0.8, 1.0): resting gas: its buffer stays as laid.
  add(p, kActive, 0.95, 0.90, 1.5, 0.0, 1.5);
  const std::size_t resting = add(p, kFrozen, 1.05, 0.90, 1.0, 0.0, 1.0);
  // A frozen particle beyond the reflecting side is no buffer.
  const std::size_t wall = add(p, kFrozen, -0.05, 0.10, 1.0, 0.0, 1.0);

  const ParticleArrays before = p;
  CHECK(refresh_outflow_buffers(p, p.size(), box, gas) == 1);
  CHECK(p.density[leaving] == Approx(3.0));
  CHECK(p.vx[leaving] == Approx(1.5));
  CHECK(p.pressure[leaving] == Approx(2.0));
  CHECK(p.energy[leaving] == Approx(2.0 / (0.4 * 3.0)));
  CHECK(p.sound_speed[leaving] == Approx(std::sqrt(1.4 * 2.0 / 3.0)));
  CHECK(p.mass[leaving] / p.density[leaving] == Approx(1.0));  // its volume stays
  CHECK(p.x[leaving] == before.x[leaving]);                    // refreshing does not move it
  for (const std::size_t k : {inflow, resting, wall}) {
    INFO("particle " << k);
    CHECK(p.density[k] == before.density[k]);
    CHECK(p.vx[k] == before.vx[k]);
    CHECK(p.mass[k] == before.mass[k]);
  }
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.region[k] == kActive) CHECK(p.density[k] == before.density[k]);  // actives untouched
  }
}

TEST_CASE("a uniform flow leaves an SPH tube through the zero-gradient end undisturbed",
          "[regression][sph]") {
  // (rho, u, p) = (1, 0.5, 1) along [0, 1], 200 particles, to t = 0.05: the gas moves five
  // spacings out through x = 1 (and in through x = 0, whose frozen rows it leaves behind: only
  // x > 0.6 is looked at, which nothing from x = 0 reaches, at u + c = 1.68, by t = 0.05).
  const GasState flow{1.0, 0.5, 0.0, 1.0};
  auto worst_deviation = [&](SphOutflow outflow) {
    Scene s = testing::tube_scene(0.0, 1.0, 0.5, 0.005, flow, flow, 0.05);
    s.sph.outflow = outflow;
    SphSimulation simulation(s);
    const RunSummary summary = testing::run_to_end(s, simulation);
    REQUIRE(summary.outcome.completed);
    const ParticleView p = *simulation.particles();
    // The lattice's own summation density (about 1e-4 above rho) is the reference.
    double reference = 0.0;
    for (std::size_t n = 0; n < p.count; ++n) {
      if (std::abs(p.position_x[n] - 0.7) < 0.003 && p.region[n] == kActive) {
        reference = p.density[n];
      }
    }
    REQUIRE(reference > 0.0);
    double worst = 0.0;
    for (std::size_t n = 0; n < p.count; ++n) {
      if (p.position_x[n] < 0.6 || p.position_x[n] > 1.0 || p.region[n] != kActive) continue;
      worst = std::max({worst, std::abs(p.density[n] / reference - 1.0),
                        std::abs(p.velocity_x[n] / 0.5 - 1.0)});
    }
    return worst;
  };
  const double zero_gradient = worst_deviation(SphOutflow::zero_gradient);
  const double frozen = worst_deviation(SphOutflow::frozen);
  INFO("largest relative deviation of density or velocity in 0.6 < x < 1: zero-gradient "
       << zero_gradient << ", frozen " << frozen);
  // Measured: zero-gradient 4e-5, frozen 0.16 (the still rows beyond x = 1 are a wall).
  CHECK(zero_gradient < 1e-3);
  CHECK(frozen > 0.05);
}
