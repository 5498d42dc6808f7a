// Tests of the exact Riemann solver against Toro, "Riemann Solvers and Numerical Methods for Fluid
// Dynamics", 3rd ed., chapter 4: the published star states of Tables 4.1-4.3, the wave relations
// (Rankine-Hugoniot, isentropes, Riemann invariants), closed-form solutions, vacuum (sec. 4.6),
// mirror symmetry and the Godunov flux.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "riemann/exact.hpp"

namespace {

using blast::RiemannFlux;
using blast::RiemannState;
using blast::StarState;

constexpr double kGamma = 1.4;

double sound_speed(const RiemannState& q) {
  return std::sqrt(kGamma * q.pressure / q.density);
}

/// Conserved variables (rho, rho u_n, rho u_t, rho E).
struct Conserved {
  double mass, normal_momentum, tangential_momentum, energy;
};

Conserved conserved(const RiemannState& q) {
  const double kinetic =
      0.5 * q.density *
      (q.normal_velocity * q.normal_velocity + q.tangential_velocity * q.tangential_velocity);
  return {q.density, q.density * q.normal_velocity, q.density * q.tangential_velocity,
          q.pressure / (kGamma - 1.0) + kinetic};
}

RiemannFlux euler_flux(const RiemannState& q) {
  const Conserved u = conserved(q);
  const double mass = q.density * q.normal_velocity;
  return {mass, mass * q.normal_velocity + q.pressure, mass * q.tangential_velocity,
          q.normal_velocity * (u.energy + q.pressure)};
}

RiemannState mirrored(RiemannState q) {
  q.normal_velocity = -q.normal_velocity;
  return q;
}

bool is_finite(const RiemannState& q) {
  return std::isfinite(q.density) && std::isfinite(q.normal_velocity) &&
         std::isfinite(q.tangential_velocity) && std::isfinite(q.pressure);
}

/// |value - published| within half a unit of the last published digit.
bool matches_published(double value, double published, double half_unit) {
  return std::abs(value - published) <= half_unit;
}

struct ToroTest {
  const char* name;
  RiemannState left, right;
  double pressure, velocity, density_left, density_right;  // Toro Tables 4.2-4.3
  double half_unit_pressure, half_unit_velocity, half_unit_density;
};

/// The star state behind the left and right waves, sampled just either side of the contact.
std::pair<RiemannState, RiemannState> star_sides(const RiemannState& left,
                                                 const RiemannState& right) {
  const StarState star = blast::exact_star_state(left, right, kGamma);
  const double offset = 1e-9 * (1.0 + std::abs(star.velocity));
  return {blast::exact_sample(left, right, kGamma, star.velocity - offset),
          blast::exact_sample(left, right, kGamma, star.velocity + offset)};
}

/// Toro's test 5 is the collision of the shocks of tests 3 and 4: its data are their star states.
std::pair<RiemannState, RiemannState> test5_from_tests_3_and_4() {
  const RiemannState behind_test3_shock =
      star_sides({1.0, 0.0, 0.0, 1000.0}, {1.0, 0.0, 0.0, 0.01}).second;
  const RiemannState behind_test4_shock =
      star_sides({1.0, 0.0, 0.0, 0.01}, {1.0, 0.0, 0.0, 100.0}).first;
  return {behind_test3_shock, behind_test4_shock};
}

const std::vector<ToroTest>& toro_tests() {
  static const std::vector<ToroTest> tests = [] {
    const auto [left5, right5] = test5_from_tests_3_and_4();
    return std::vector<ToroTest>{
        {"1",
         {1.0, 0.0, 0.0, 1.0},
         {0.125, 0.0, 0.0, 0.1},
         0.30313,
         0.92745,
         0.42632,
         0.26557,
         5e-6,
         5e-6,
         5e-6},
        {"2",
         {1.0, -2.0, 0.0, 0.4},
         {1.0, 2.0, 0.0, 0.4},
         0.00189,
         0.00000,
         0.02185,
         0.02185,
         5e-6,
         5e-6,
         5e-6},
        {"3",
         {1.0, 0.0, 0.0, 1000.0},
         {1.0, 0.0, 0.0, 0.01},
         460.894,
         19.5975,
         0.57506,
         5.99924,
         5e-4,
         5e-5,
         5e-6},
        {"4",
         {1.0, 0.0, 0.0, 0.01},
         {1.0, 0.0, 0.0, 100.0},
         46.0950,
         -6.19633,
         5.99242,
         0.57511,
         5e-5,
         5e-6,
         5e-6},
        {"5", left5, right5, 1691.64, 8.68975, 14.2823, 31.0426, 5e-3, 5e-6, 5e-5},
    };
  }();
  return tests;
}

/// Every state of the five tests sampled on a fine grid of s, across all waves.
std::vector<double> similarity_grid(double extent) {
  std::vector<double> grid;
  for (int i = -2000; i <= 2000; ++i) grid.push_back(extent * (i + 0.2718281828) / 2000.0);
  return grid;
}

/// Checks that a star state satisfies the wave relations with its initial state for the left
/// wave of the solution `sample`: the Rankine-Hugoniot conditions across a shock (p* > p_K) that
/// sits at the speed given by mass conservation, or the isentrope and the Riemann invariant
/// u + 2 c / (gamma - 1) across a rarefaction whose head moves at u_K - c_K. The right wave is
/// checked as the left wave of the mirrored problem.
template <typename Sample>
void check_left_wave(const RiemannState& initial, const RiemannState& star, Sample sample) {
  const auto offset = [&](double speed) {
    return 1e-9 * (std::abs(speed) + std::abs(initial.normal_velocity) + sound_speed(initial));
  };
  if (star.pressure > initial.pressure) {
    const Conserved u0 = conserved(initial);
    const Conserved u1 = conserved(star);
    const RiemannFlux f0 = euler_flux(initial);
    const RiemannFlux f1 = euler_flux(star);
    const double shock_speed = (f1.mass - f0.mass) / (u1.mass - u0.mass);
    const double momentum_scale = std::abs(f1.normal_momentum) + std::abs(f0.normal_momentum);
    const double energy_scale = std::abs(f1.energy) + std::abs(f0.energy);
    CHECK(std::abs(shock_speed * (u1.normal_momentum - u0.normal_momentum) -
                   (f1.normal_momentum - f0.normal_momentum)) <= 1e-8 * momentum_scale);
    CHECK(std::abs(shock_speed * (u1.energy - u0.energy) - (f1.energy - f0.energy)) <=
          1e-8 * energy_scale);
    CHECK(shock_speed < star.normal_velocity);
    CHECK(sample(shock_speed - offset(shock_speed)).density == initial.density);
    CHECK(sample(shock_speed + offset(shock_speed)).density == Approx(star.density).epsilon(1e-12));
  } else {
    const double entropy = initial.pressure / std::pow(initial.density, kGamma);
    CHECK(star.pressure / std::pow(star.density, kGamma) == Approx(entropy).epsilon(1e-9));
    const auto invariant = [](const RiemannState& q) {
      return q.normal_velocity + 2.0 * sound_speed(q) / (kGamma - 1.0);
    };
    CHECK(invariant(star) ==
          Approx(invariant(initial)).epsilon(1e-9).margin(1e-9 * sound_speed(initial)));
    if (star.pressure < initial.pressure) {
      const double head = initial.normal_velocity - sound_speed(initial);
      CHECK(sample(head - offset(head)).density == initial.density);
      CHECK(sample(head + offset(head)).density < initial.density);
    }
  }
}

/// Checks both waves of the problem against the wave relations.
void check_wave_relations(const RiemannState& left, const RiemannState& right) {
  const auto [star_left, star_right] = star_sides(left, right);
  check_left_wave(left, star_left,
                  [&](double s) { return blast::exact_sample(left, right, kGamma, s); });
  check_left_wave(mirrored(right), mirrored(star_right),
                  [&](double s) { return mirrored(blast::exact_sample(left, right, kGamma, -s)); });
}

}  // namespace

TEST_CASE("exact: Toro tests 1-5 reproduce the star states of Toro Tables 4.2-4.3",
          "[riemann][exact]") {
  for (const ToroTest& test : toro_tests()) {
    INFO("Toro test " << test.name);
    const StarState star = blast::exact_star_state(test.left, test.right, kGamma);
    const auto [star_left, star_right] = star_sides(test.left, test.right);
    CHECK(matches_published(star.pressure, test.pressure, test.half_unit_pressure));
    CHECK(matches_published(star.velocity, test.velocity, test.half_unit_velocity));
    CHECK(matches_published(star_left.density, test.density_left, test.half_unit_density));
    CHECK(matches_published(star_right.density, test.density_right, test.half_unit_density));
  }
}

TEST_CASE("exact: test 5 with the rounded data of Toro Table 4.1", "[riemann][exact]") {
  // Table 4.2 was computed from the unrounded star states of tests 3 and 4; the six-digit data
  // of Table 4.1 move p* to 1691.647 and u* to 8.68977. The data are rounded to <= 2.6e-6
  // relative, so p* and u* must stay within 1e-5 relative of the published values.
  const StarState star = blast::exact_star_state({5.99924, 19.5975, 0.0, 460.894},
                                                 {5.99242, -6.19633, 0.0, 46.0950}, kGamma);
  CHECK(star.pressure == Approx(1691.64).epsilon(1e-5));
  CHECK(star.velocity == Approx(8.68975).epsilon(1e-5));
}

TEST_CASE("exact: star states satisfy the wave relations, also for extreme data",
          "[riemann][exact]") {
  std::vector<std::pair<RiemannState, RiemannState>> problems;
  for (const ToroTest& test : toro_tests()) problems.push_back({test.left, test.right});
  problems.push_back({{1.0, 0.0, 0.0, 1e10}, {1.0, 0.0, 0.0, 1e-10}});
  problems.push_back({{1e-6, 0.0, 0.0, 1e-8}, {1e4, 0.0, 0.0, 1e8}});
  problems.push_back({{2.0, 30.0, 0.0, 0.01}, {0.5, -30.0, 0.0, 1e3}});
  for (const auto& [left, right] : problems) {
    INFO("left p = " << left.pressure << ", right p = " << right.pressure);
    const auto [star_left, star_right] = star_sides(left, right);
    CHECK(star_left.pressure == Approx(star_right.pressure).epsilon(1e-14));
    CHECK(star_left.normal_velocity == star_right.normal_velocity);
    check_wave_relations(left, right);
  }
}

TEST_CASE("exact: closed-form star pressures", "[riemann][exact]") {
  SECTION("two rarefactions: the closed-form p* and u* of the TRRS (Toro sec. 9.4.1)") {
    const RiemannState left{1.0, -0.5, 0.0, 1.0};
    const RiemannState right{0.5, 1.0, 0.0, 0.3};
    const double z = (kGamma - 1.0) / (2.0 * kGamma);
    const double c_left = sound_speed(left);
    const double c_right = sound_speed(right);
    const double pressure = std::pow(
        (c_left + c_right - 0.5 * (kGamma - 1.0) * (right.normal_velocity - left.normal_velocity)) /
            (c_left / std::pow(left.pressure, z) + c_right / std::pow(right.pressure, z)),
        1.0 / z);
    const double ratio = std::pow(left.pressure / right.pressure, z);
    const double velocity =
        (ratio * left.normal_velocity / c_left + right.normal_velocity / c_right +
         2.0 * (ratio - 1.0) / (kGamma - 1.0)) /
        (ratio / c_left + 1.0 / c_right);
    const StarState star = blast::exact_star_state(left, right, kGamma);
    REQUIRE(star.pressure < right.pressure);
    CHECK(star.pressure == Approx(pressure).epsilon(1e-12));
    CHECK(star.velocity == Approx(velocity).epsilon(1e-12));
  }
  SECTION("two rarefactions on the verge of vacuum: p* / p = 1e-42") {
    // (rho, -u, p) / (rho, u, p): (p*/p)^((gamma-1)/(2 gamma)) = 1 - (gamma-1) u / (2 c).
    const double c = std::sqrt(kGamma);
    const double u = (1.0 - 1e-6) * 2.0 * c / (kGamma - 1.0);
    const StarState star = blast::exact_star_state({1.0, -u, 0.0, 1.0}, {1.0, u, 0.0, 1.0}, kGamma);
    const double pressure =
        std::pow(1.0 - 0.5 * (kGamma - 1.0) * u / c, 2.0 * kGamma / (kGamma - 1.0));
    CHECK(star.pressure > 0.0);
    CHECK(star.pressure == Approx(pressure).epsilon(1e-6));
    CHECK(star.velocity == 0.0);
  }
  SECTION("two rarefactions close to vacuum: Newton stalls, bisection takes over") {
    // u_R - u_L = (1 - delta) 2 (c_L + c_R) / (gamma - 1) gives p* / p ~ delta^7. Cancellation
    // in f(p) then limits the relative change of the Newton iterates to about 1e-16 / delta,
    // above the 1e-12 tolerance for most of these, which exercises the bisection fallback.
    std::mt19937 generator(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < 300; ++i) {
      const double delta = std::pow(10.0, -3.0 - 3.0 * unit(generator));
      RiemannState left{0.2 + unit(generator), 0.0, 0.0, 0.2 + unit(generator)};
      RiemannState right{0.2 + unit(generator), 0.0, 0.0, 0.2 + unit(generator)};
      const double jump =
          (1.0 - delta) * 2.0 * (sound_speed(left) + sound_speed(right)) / (kGamma - 1.0);
      const double share = unit(generator);
      left.normal_velocity = -share * jump;
      right.normal_velocity = (1.0 - share) * jump;
      const double z = (kGamma - 1.0) / (2.0 * kGamma);  // closed form, as above
      const double pressure =
          std::pow((sound_speed(left) + sound_speed(right) -
                    0.5 * (kGamma - 1.0) * (right.normal_velocity - left.normal_velocity)) /
                       (sound_speed(left) / std::pow(left.pressure, z) +
                        sound_speed(right) / std::pow(right.pressure, z)),
                   1.0 / z);
      INFO("delta = " << delta << ", closed-form p* = " << pressure);
      CHECK(blast::exact_star_state(left, right, kGamma).pressure ==
            Approx(pressure).epsilon(1e-6));
    }
  }
  SECTION("two shocks: symmetric collisions from weak to Mach 100") {
    // (p* - p)^2 = (u^2 / A) (p* + B), A = 2 / ((gamma+1) rho), B = (gamma-1)/(gamma+1) p.
    for (const double u : {0.01, 1.0, 20.0, 100.0 * std::sqrt(kGamma)}) {
      INFO("u = " << u);
      const double a = 2.0 / (kGamma + 1.0);
      const double b = (kGamma - 1.0) / (kGamma + 1.0);
      const double k = u * u / a;
      const double jump = 0.5 * (k + std::sqrt(k * k + 4.0 * k * (1.0 + b)));
      const StarState star =
          blast::exact_star_state({1.0, u, 0.0, 1.0}, {1.0, -u, 0.0, 1.0}, kGamma);
      CHECK(star.pressure == Approx(1.0 + jump).epsilon(1e-12));
      CHECK(std::abs(star.velocity) <= 1e-12 * u);
    }
  }
}

TEST_CASE("exact: the initial states lie outside the wave fan", "[riemann][exact]") {
  for (const ToroTest& test : toro_tests()) {
    INFO("Toro test " << test.name);
    const RiemannState far_left = blast::exact_sample(test.left, test.right, kGamma, -100.0);
    const RiemannState far_right = blast::exact_sample(test.left, test.right, kGamma, 100.0);
    CHECK(far_left.density == test.left.density);
    CHECK(far_left.normal_velocity == test.left.normal_velocity);
    CHECK(far_left.pressure == test.left.pressure);
    CHECK(far_right.density == test.right.density);
    CHECK(far_right.normal_velocity == test.right.normal_velocity);
    CHECK(far_right.pressure == test.right.pressure);
  }
}

TEST_CASE("exact: the rarefaction fan of test 1 is continuous and a simple wave",
          "[riemann][exact]") {
  const ToroTest& test = toro_tests()[0];
  const StarState star = blast::exact_star_state(test.left, test.right, kGamma);
  const double head = -sound_speed(test.left);
  const double tail = star.velocity - sound_speed(star_sides(test.left, test.right).first);
  REQUIRE(head < tail);
  const double epsilon = 1e-9;
  for (const double edge : {head, tail}) {
    const RiemannState before = blast::exact_sample(test.left, test.right, kGamma, edge - epsilon);
    const RiemannState after = blast::exact_sample(test.left, test.right, kGamma, edge + epsilon);
    CHECK(std::abs(after.density - before.density) < 1e-7);
    CHECK(std::abs(after.normal_velocity - before.normal_velocity) < 1e-7);
    CHECK(std::abs(after.pressure - before.pressure) < 1e-7);
  }
  // Inside the fan, u - c = s (the C- characteristics), and the left isentrope and Riemann
  // invariant u + 2 c / (gamma - 1) hold.
  double previous_density = test.left.density;
  for (int i = 1; i < 50; ++i) {
    const double s = head + (tail - head) * i / 50.0;
    const RiemannState q = blast::exact_sample(test.left, test.right, kGamma, s);
    CHECK(q.normal_velocity - sound_speed(q) == Approx(s).margin(1e-12));
    CHECK(q.density < previous_density);
    check_left_wave(test.left, q, [&](double x) {
      return blast::exact_sample(test.left, test.right, kGamma, x);
    });
    previous_density = q.density;
  }
}

TEST_CASE("exact: pressure and velocity are continuous at the contact", "[riemann][exact]") {
  for (const ToroTest& test : toro_tests()) {
    INFO("Toro test " << test.name);
    const auto [star_left, star_right] = star_sides(test.left, test.right);
    CHECK(star_left.pressure == Approx(star_right.pressure).epsilon(1e-14));
    CHECK(star_left.normal_velocity == star_right.normal_velocity);
  }
  // Test 1 has a density jump 0.42632 -> 0.26557 there (Table 4.3).
  const auto [star_left, star_right] = star_sides(toro_tests()[0].left, toro_tests()[0].right);
  CHECK(star_left.density - star_right.density > 0.16);
}

TEST_CASE("exact: mirror symmetry x -> -x", "[riemann][exact]") {
  std::vector<std::pair<RiemannState, RiemannState>> problems;
  for (const ToroTest& test : toro_tests()) problems.push_back({test.left, test.right});
  problems.push_back({{1.0, -5.0, 0.3, 0.4}, {1.0, 5.0, -0.2, 0.4}});  // vacuum generation
  problems.push_back({{1.0, 0.5, 0.3, 1.0}, {0.0, 0.0, 0.0, 0.0}});    // vacuum right state
  problems.push_back({{2.0, 1.0, 0.3, 3.0}, {0.7, -0.4, -0.6, 0.2}});
  for (const auto& [left, right] : problems) {
    for (const double s : similarity_grid(60.0)) {
      const RiemannState q = blast::exact_sample(left, right, kGamma, s);
      const RiemannState m = blast::exact_sample(mirrored(right), mirrored(left), kGamma, -s);
      INFO("s = " << s);
      CHECK(m.density == Approx(q.density).epsilon(1e-12));
      CHECK(-m.normal_velocity == Approx(q.normal_velocity).epsilon(1e-12).margin(1e-12));
      CHECK(m.tangential_velocity == q.tangential_velocity);
      CHECK(m.pressure == Approx(q.pressure).epsilon(1e-12));
    }
  }
}

TEST_CASE("exact: vacuum generation (1, -5, 0.4) / (1, 5, 0.4)", "[riemann][exact]") {
  const RiemannState left{1.0, -5.0, 0.1, 0.4};
  const RiemannState right{1.0, 5.0, -0.1, 0.4};
  const double front = -5.0 + 2.0 * sound_speed(left) / (kGamma - 1.0);  // S_*L, Toro sec. 4.6
  REQUIRE(front < 0.0);
  const StarState star = blast::exact_star_state(left, right, kGamma);
  CHECK(star.pressure == 0.0);
  CHECK(star.velocity == Approx(0.0).margin(1e-15));
  for (const double s : similarity_grid(20.0)) {
    const RiemannState q = blast::exact_sample(left, right, kGamma, s);
    INFO("s = " << s);
    REQUIRE(is_finite(q));
    CHECK(q.density >= 0.0);
    CHECK(q.pressure >= 0.0);
    if (std::abs(s) < -front) {
      CHECK(q.density == 0.0);
      CHECK(q.pressure == 0.0);
    } else {
      CHECK(q.density > 0.0);
    }
  }
  // The fan ends continuously in vacuum at the front.
  CHECK(blast::exact_sample(left, right, kGamma, front - 1e-9).density < 1e-30);
  const RiemannFlux flux = blast::exact_flux(left, right, kGamma);
  CHECK(flux.mass == 0.0);
  CHECK(flux.normal_momentum == 0.0);
  CHECK(flux.tangential_momentum == 0.0);
  CHECK(flux.energy == 0.0);
}

TEST_CASE("exact: gas expanding into a vacuum", "[riemann][exact]") {
  const RiemannState gas{1.0, 0.5, 0.3, 1.0};
  const RiemannState vacuum{0.0, 0.0, 0.0, 0.0};
  const double head = gas.normal_velocity - sound_speed(gas);
  const double front = gas.normal_velocity + 2.0 * sound_speed(gas) / (kGamma - 1.0);

  SECTION("vacuum right state") {
    const StarState star = blast::exact_star_state(gas, vacuum, kGamma);
    CHECK(star.pressure == 0.0);
    CHECK(star.velocity == Approx(front).epsilon(1e-15));
    for (const double s : similarity_grid(20.0)) {
      const RiemannState q = blast::exact_sample(gas, vacuum, kGamma, s);
      INFO("s = " << s);
      REQUIRE(is_finite(q));
      if (s <= head) {
        CHECK(q.density == gas.density);
      } else if (s < front) {  // left rarefaction fan: u - c = s, invariant and isentrope kept
        CHECK(q.density > 0.0);
        CHECK(q.normal_velocity - sound_speed(q) == Approx(s).margin(1e-12));
        check_left_wave(gas, q,
                        [&](double x) { return blast::exact_sample(gas, vacuum, kGamma, x); });
      } else {
        CHECK(q.density == 0.0);
        CHECK(q.pressure == 0.0);
      }
    }
    // s = 0 lies in the fan: the Godunov state is sonic, u = c = 2 (c_L + (gamma-1) u_L / 2) /
    // (gamma + 1), and carries the gas's tangential velocity.
    const RiemannState face = blast::exact_sample(gas, vacuum, kGamma, 0.0);
    const double sonic_velocity =
        2.0 / (kGamma + 1.0) * (sound_speed(gas) + 0.5 * (kGamma - 1.0) * gas.normal_velocity);
    CHECK(face.normal_velocity == Approx(sonic_velocity).epsilon(1e-14));
    CHECK(sound_speed(face) == Approx(sonic_velocity).epsilon(1e-14));
    const RiemannFlux flux = blast::exact_flux(gas, vacuum, kGamma);
    const RiemannFlux expected = euler_flux(face);
    CHECK(flux.mass == Approx(expected.mass).epsilon(1e-14));
    CHECK(flux.normal_momentum == Approx(expected.normal_momentum).epsilon(1e-14));
    CHECK(flux.tangential_momentum == Approx(0.3 * expected.mass).epsilon(1e-14));
    CHECK(flux.energy == Approx(expected.energy).epsilon(1e-14));
  }
  SECTION("vacuum left state") {
    const StarState star = blast::exact_star_state(vacuum, mirrored(gas), kGamma);
    CHECK(star.pressure == 0.0);
    CHECK(star.velocity == Approx(-front).epsilon(1e-15));
    CHECK(blast::exact_sample(vacuum, mirrored(gas), kGamma, -front - 0.1).density == 0.0);
    CHECK(blast::exact_sample(vacuum, mirrored(gas), kGamma, -head + 0.1).density == gas.density);
    const RiemannFlux flux = blast::exact_flux(vacuum, mirrored(gas), kGamma);
    const RiemannFlux expected = blast::exact_flux(gas, vacuum, kGamma);
    CHECK(flux.mass == Approx(-expected.mass).epsilon(1e-14));
    CHECK(flux.normal_momentum == Approx(expected.normal_momentum).epsilon(1e-14));
  }
  SECTION("vacuum on both sides") {
    const RiemannState q = blast::exact_sample(vacuum, vacuum, kGamma, 0.3);
    CHECK(q.density == 0.0);
    CHECK(q.pressure == 0.0);
    const RiemannFlux flux = blast::exact_flux(vacuum, vacuum, kGamma);
    CHECK(flux.mass == 0.0);
    CHECK(flux.energy == 0.0);
  }
}

TEST_CASE("exact: Godunov flux of supersonic flow is the upwind Euler flux", "[riemann][exact]") {
  const RiemannState fast{1.0, 2.5, 0.4, 1.0};  // Mach 2.1
  const RiemannState ahead{0.8, 2.6, -0.3, 0.9};
  SECTION("flow to the right: F(U_L)") {
    const RiemannFlux flux = blast::exact_flux(fast, ahead, kGamma);
    const RiemannFlux expected = euler_flux(fast);
    CHECK(flux.mass == Approx(expected.mass).epsilon(1e-15));
    CHECK(flux.normal_momentum == Approx(expected.normal_momentum).epsilon(1e-15));
    CHECK(flux.tangential_momentum == Approx(expected.tangential_momentum).epsilon(1e-15));
    CHECK(flux.energy == Approx(expected.energy).epsilon(1e-15));
  }
  SECTION("flow to the left: F(U_R)") {
    const RiemannFlux flux = blast::exact_flux(mirrored(ahead), mirrored(fast), kGamma);
    const RiemannFlux expected = euler_flux(mirrored(fast));
    CHECK(flux.mass == Approx(expected.mass).epsilon(1e-15));
    CHECK(flux.normal_momentum == Approx(expected.normal_momentum).epsilon(1e-15));
    CHECK(flux.tangential_momentum == Approx(expected.tangential_momentum).epsilon(1e-15));
    CHECK(flux.energy == Approx(expected.energy).epsilon(1e-15));
  }
}

TEST_CASE("exact: a stationary normal shock satisfies Rankine-Hugoniot", "[riemann][exact]") {
  for (const double mach : {1.5, 3.0, 10.0}) {
    INFO("upstream Mach number " << mach);
    // Normal-shock relations: upstream on the left, flowing to the right.
    const RiemannState upstream{1.0, mach * std::sqrt(kGamma), 0.2, 1.0};
    const double m2 = mach * mach;
    const double density = (kGamma + 1.0) * m2 / ((kGamma - 1.0) * m2 + 2.0);
    const RiemannState downstream{density, upstream.normal_velocity / density, 0.2,
                                  1.0 + 2.0 * kGamma / (kGamma + 1.0) * (m2 - 1.0)};
    const StarState star = blast::exact_star_state(upstream, downstream, kGamma);
    CHECK(star.pressure == Approx(downstream.pressure).epsilon(1e-12));
    CHECK(star.velocity == Approx(downstream.normal_velocity).epsilon(1e-12));
    const RiemannFlux flux = blast::exact_flux(upstream, downstream, kGamma);
    for (const RiemannFlux& side : {euler_flux(upstream), euler_flux(downstream)}) {
      CHECK(flux.mass == Approx(side.mass).epsilon(1e-12));
      CHECK(flux.normal_momentum == Approx(side.normal_momentum).epsilon(1e-12));
      CHECK(flux.tangential_momentum == Approx(side.tangential_momentum).epsilon(1e-12));
      CHECK(flux.energy == Approx(side.energy).epsilon(1e-12));
    }
  }
}

TEST_CASE("exact: consistency F(U, U) = F(U)", "[riemann][exact]") {
  // States on a coarse binary grid, so that every product in F(U) is exact and the comparison
  // does not depend on how the compiler contracts a * b + c.
  std::mt19937 generator(20240611);
  std::uniform_int_distribution<int> positive(1, 64);
  std::uniform_int_distribution<int> signed_value(-40, 40);
  for (int i = 0; i < 2000; ++i) {
    const RiemannState q{positive(generator) / 8.0, signed_value(generator) / 8.0,
                         signed_value(generator) / 8.0, positive(generator) / 8.0};
    const RiemannFlux flux = blast::exact_flux(q, q, kGamma);
    const RiemannFlux expected = euler_flux(q);
    CHECK(flux.mass == expected.mass);
    CHECK(flux.normal_momentum == expected.normal_momentum);
    CHECK(flux.tangential_momentum == expected.tangential_momentum);
    CHECK(flux.energy == expected.energy);
  }
}

TEST_CASE("exact: the tangential velocity is carried by the contact", "[riemann][exact]") {
  const RiemannState left{1.0, 0.0, 0.3, 1.0};
  const RiemannState right{0.125, 0.0, -0.7, 0.1};
  const auto [star_left, star_right] = star_sides(left, right);
  CHECK(star_left.tangential_velocity == 0.3);
  CHECK(star_right.tangential_velocity == -0.7);

  const RiemannFlux to_right = blast::exact_flux(left, right, kGamma);  // u* > 0: left's
  REQUIRE(to_right.mass > 0.0);
  CHECK(to_right.tangential_momentum == Approx(0.3 * to_right.mass).epsilon(1e-15));
  const RiemannFlux to_left = blast::exact_flux(mirrored(right), mirrored(left), kGamma);
  REQUIRE(to_left.mass < 0.0);
  CHECK(to_left.tangential_momentum == Approx(0.3 * to_left.mass).epsilon(1e-15));
  const RiemannFlux reversed = blast::exact_flux({1.0, 0.0, 0.3, 0.1}, {0.125, 0.0, -0.7, 1.0},
                                                 kGamma);  // u* < 0: right's
  REQUIRE(reversed.mass < 0.0);
  CHECK(reversed.tangential_momentum == Approx(-0.7 * reversed.mass).epsilon(1e-15));
}
