// Tests of the HLLC Riemann solver (Toro, "Riemann Solvers and Numerical Methods for Fluid
// Dynamics", 3rd ed., chapter 10): a literal evaluation of Toro's equations, exact resolution of
// contacts, stationary shocks, comparison with the exact solver, positivity near vacuum,
// consistency and the advection of the tangential velocity.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "riemann/exact.hpp"
#include "riemann/hllc.hpp"

namespace {

using blast::RiemannFlux;
using blast::RiemannState;
using blast::StarState;

constexpr double kGamma = 1.4;

double sound_speed(const RiemannState& q) {
  return std::sqrt(kGamma * q.pressure / q.density);
}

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

bool is_finite(const RiemannFlux& f) {
  return std::isfinite(f.mass) && std::isfinite(f.normal_momentum) &&
         std::isfinite(f.tangential_momentum) && std::isfinite(f.energy);
}

void check_close(const RiemannFlux& actual, const RiemannFlux& expected, double tolerance) {
  const double scale = std::abs(expected.mass) + std::abs(expected.normal_momentum) +
                       std::abs(expected.tangential_momentum) + std::abs(expected.energy);
  CHECK(std::abs(actual.mass - expected.mass) <= tolerance * scale);
  CHECK(std::abs(actual.normal_momentum - expected.normal_momentum) <= tolerance * scale);
  CHECK(std::abs(actual.tangential_momentum - expected.tangential_momentum) <= tolerance * scale);
  CHECK(std::abs(actual.energy - expected.energy) <= tolerance * scale);
}

/// Toro's estimates of p* (PVRS sec. 9.3, TRRS sec. 9.4.1, TSRS sec. 9.4.2), written out.
double pvrs_pressure(const RiemannState& l, const RiemannState& r) {
  return 0.5 * (l.pressure + r.pressure) - 0.125 * (r.normal_velocity - l.normal_velocity) *
                                               (l.density + r.density) *
                                               (sound_speed(l) + sound_speed(r));
}

double trrs_pressure(const RiemannState& l, const RiemannState& r) {
  const double z = (kGamma - 1.0) / (2.0 * kGamma);
  return std::pow(
      (sound_speed(l) + sound_speed(r) -
       0.5 * (kGamma - 1.0) * (r.normal_velocity - l.normal_velocity)) /
          (sound_speed(l) / std::pow(l.pressure, z) + sound_speed(r) / std::pow(r.pressure, z)),
      1.0 / z);
}

double tsrs_pressure(const RiemannState& l, const RiemannState& r) {  // p0 = p_PVRS
  const double p0 = std::max(0.0, pvrs_pressure(l, r));
  const auto g = [p0](const RiemannState& q) {
    return std::sqrt(2.0 / ((kGamma + 1.0) * q.density) /
                     ((kGamma - 1.0) / (kGamma + 1.0) * q.pressure + p0));
  };
  return (g(l) * l.pressure + g(r) * r.pressure - (r.normal_velocity - l.normal_velocity)) /
         (g(l) + g(r));
}

/// HLLC exactly as printed in Toro: S_K from eqs. 10.59-10.61 for the given p*, S* from eq.
/// 10.37, p* from eq. 10.36, U*K from eq. 10.39 and F*K from eq. 10.38.
struct LiteralHllc {
  RiemannFlux flux;
  StarState star;
};

LiteralHllc literal_hllc(const RiemannState& l, const RiemannState& r, double pressure_estimate) {
  const auto q = [&](const RiemannState& s) {
    return pressure_estimate <= s.pressure
               ? 1.0
               : std::sqrt(1.0 + (kGamma + 1.0) / (2.0 * kGamma) *
                                     (pressure_estimate / s.pressure - 1.0));
  };
  const double speed_l = l.normal_velocity - sound_speed(l) * q(l);
  const double speed_r = r.normal_velocity + sound_speed(r) * q(r);
  const double speed_star =
      (r.pressure - l.pressure + l.density * l.normal_velocity * (speed_l - l.normal_velocity) -
       r.density * r.normal_velocity * (speed_r - r.normal_velocity)) /
      (l.density * (speed_l - l.normal_velocity) - r.density * (speed_r - r.normal_velocity));
  const double pressure_star =
      l.pressure + l.density * (speed_l - l.normal_velocity) * (speed_star - l.normal_velocity);
  const auto star_flux = [&](const RiemannState& s, double speed) {
    const Conserved u = conserved(s);
    const double factor = s.density * (speed - s.normal_velocity) / (speed - speed_star);
    const Conserved star{
        factor, factor * speed_star, factor * s.tangential_velocity,
        factor * (u.energy / s.density +
                  (speed_star - s.normal_velocity) *
                      (speed_star + s.pressure / (s.density * (speed - s.normal_velocity))))};
    const RiemannFlux f = euler_flux(s);
    return RiemannFlux{
        f.mass + speed * (star.mass - u.mass),
        f.normal_momentum + speed * (star.normal_momentum - u.normal_momentum),
        f.tangential_momentum + speed * (star.tangential_momentum - u.tangential_momentum),
        f.energy + speed * (star.energy - u.energy)};
  };
  RiemannFlux flux;
  if (0.0 <= speed_l) {
    flux = euler_flux(l);
  } else if (0.0 <= speed_star) {
    flux = star_flux(l, speed_l);
  } else if (0.0 < speed_r) {
    flux = star_flux(r, speed_r);
  } else {
    flux = euler_flux(r);
  }
  return {flux, {pressure_star, speed_star}};
}

/// States of a stationary normal shock of upstream Mach number `mach`.
std::pair<RiemannState, RiemannState> stationary_shock(double mach) {
  const RiemannState upstream{1.0, mach * std::sqrt(kGamma), -0.4, 1.0};
  const double m2 = mach * mach;
  const double density = (kGamma + 1.0) * m2 / ((kGamma - 1.0) * m2 + 2.0);
  return {upstream,
          {density, upstream.normal_velocity / density, -0.4,
           1.0 + 2.0 * kGamma / (kGamma + 1.0) * (m2 - 1.0)}};
}

/// One first-order Godunov step of the two cells next to the face, with Courant number 0.5
/// based on |u| + c: returns the updated states' minimum density and pressure.
std::pair<double, double> min_density_pressure_after_step(const RiemannState& l,
                                                          const RiemannState& r) {
  const double max_speed = std::max(std::abs(l.normal_velocity) + sound_speed(l),
                                    std::abs(r.normal_velocity) + sound_speed(r));
  const double dt_over_dx = 0.5 / max_speed;
  const RiemannFlux face = blast::hllc_flux(l, r, kGamma);
  double min_density = INFINITY;
  double min_pressure = INFINITY;
  for (const auto& [state, sign] : {std::pair{l, 1.0}, std::pair{r, -1.0}}) {
    // Left cell: U - dt/dx (F_face - F(U)); right cell: U - dt/dx (F(U) - F_face).
    const Conserved u = conserved(state);
    const RiemannFlux f = euler_flux(state);
    const Conserved next{
        u.mass - sign * dt_over_dx * (face.mass - f.mass),
        u.normal_momentum - sign * dt_over_dx * (face.normal_momentum - f.normal_momentum),
        u.tangential_momentum -
            sign * dt_over_dx * (face.tangential_momentum - f.tangential_momentum),
        u.energy - sign * dt_over_dx * (face.energy - f.energy)};
    const double kinetic = 0.5 *
                           (next.normal_momentum * next.normal_momentum +
                            next.tangential_momentum * next.tangential_momentum) /
                           next.mass;
    min_density = std::min(min_density, next.mass);
    min_pressure = std::min(min_pressure, (kGamma - 1.0) * (next.energy - kinetic));
  }
  return {min_density, min_pressure};
}

const RiemannState kToro1Left{1.0, 0.0, 0.0, 1.0}, kToro1Right{0.125, 0.0, 0.0, 0.1};
const RiemannState kToro2Left{1.0, -2.0, 0.0, 0.4}, kToro2Right{1.0, 2.0, 0.0, 0.4};
const RiemannState kToro3Left{1.0, 0.0, 0.0, 1000.0}, kToro3Right{1.0, 0.0, 0.0, 0.01};
const RiemannState kToro4Left{1.0, 0.0, 0.0, 0.01}, kToro4Right{1.0, 0.0, 0.0, 100.0};
const RiemannState kToro5Left{5.99924, 19.5975, 0.0, 460.894};
const RiemannState kToro5Right{5.99242, -6.19633, 0.0, 46.0950};

}  // namespace

TEST_CASE("hllc: matches a literal evaluation of Toro's equations", "[riemann][hllc]") {
  struct Case {
    const char* name;
    RiemannState left, right;
    double pressure_estimate;
  };
  // Each case sits in one branch of the adaptive estimate (Toro sec. 9.5.1) and one flux region.
  const RiemannState weak_left{1.0, 0.1, 0.2, 1.0};
  const RiemannState weak_right{0.9, 0.0, -0.3, 0.8};
  const std::vector<Case> cases{
      {"PVRS, weak waves (F*L)", weak_left, weak_right, pvrs_pressure(weak_left, weak_right)},
      {"TSRS, Toro test 1 (F*L)", kToro1Left, kToro1Right, tsrs_pressure(kToro1Left, kToro1Right)},
      {"TRRS, Toro test 2 (F*L)", kToro2Left, kToro2Right, trrs_pressure(kToro2Left, kToro2Right)},
      {"TSRS, Toro test 3 (F*L)", kToro3Left, kToro3Right, tsrs_pressure(kToro3Left, kToro3Right)},
      {"TSRS, Toro test 4 (F*R)", kToro4Left, kToro4Right, tsrs_pressure(kToro4Left, kToro4Right)},
      {"TSRS, Toro test 5 (F_L)", kToro5Left, kToro5Right, tsrs_pressure(kToro5Left, kToro5Right)},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const LiteralHllc expected = literal_hllc(c.left, c.right, c.pressure_estimate);
    check_close(blast::hllc_flux(c.left, c.right, kGamma), expected.flux, 1e-13);
    const StarState star = blast::hllc_star_state(c.left, c.right, kGamma);
    CHECK(star.pressure == Approx(expected.star.pressure).epsilon(1e-12).margin(1e-14));
    CHECK(star.velocity == Approx(expected.star.velocity).epsilon(1e-12).margin(1e-14));
  }
}

TEST_CASE("hllc: an isolated stationary contact is exact", "[riemann][hllc]") {
  const RiemannState left{1.0, 0.0, 0.5, 1.0};
  const RiemannState right{0.2, 0.0, -0.3, 1.0};
  const RiemannFlux flux = blast::hllc_flux(left, right, kGamma);
  CHECK(flux.mass == 0.0);
  CHECK(flux.normal_momentum == 1.0);
  CHECK(flux.tangential_momentum == 0.0);
  CHECK(flux.energy == 0.0);
  const StarState star = blast::hllc_star_state(left, right, kGamma);
  CHECK(star.pressure == 1.0);
  CHECK(star.velocity == 0.0);
}

TEST_CASE("hllc: an isolated stationary shock", "[riemann][hllc]") {
  // HLLC is exact for an isolated shock when S_L is the shock speed, i.e. when the estimate of
  // p* is the downstream pressure. The adaptive estimate (TSRS here) is not exact for a single
  // shock, so:
  //  - Mach 1.5-5: TSRS overestimates p* by 0.1-0.9 %, S_L is slightly negative instead of 0,
  //    and the flux misses the Rankine-Hugoniot flux by up to 0.54 % of |F| (Mach 3; its mass
  //    flux is 1.25 % low). Tolerance: 1 % of |F| = |F_mass| + |F_momenta| + |F_energy|.
  //  - Mach 10: TSRS underestimates p* by 1.3 %, S_L > 0, and the flux is the upwind F(U_L),
  //    which is the Rankine-Hugoniot flux.
  for (const double mach : {1.5, 2.0, 3.0, 5.0}) {
    INFO("upstream Mach number " << mach);
    const auto [upstream, downstream] = stationary_shock(mach);
    const RiemannFlux flux = blast::hllc_flux(upstream, downstream, kGamma);
    check_close(flux, euler_flux(upstream), 0.01);
    check_close(flux, euler_flux(downstream), 0.01);
    CHECK(flux.tangential_momentum == Approx(-0.4 * flux.mass).epsilon(1e-14));
    // The mirrored shock (upstream on the right) gives the mirrored flux.
    const RiemannFlux mirror = blast::hllc_flux(mirrored(downstream), mirrored(upstream), kGamma);
    CHECK(mirror.mass == Approx(-flux.mass).epsilon(1e-14));
    CHECK(mirror.normal_momentum == Approx(flux.normal_momentum).epsilon(1e-14));
  }
  const auto [upstream, downstream] = stationary_shock(10.0);
  check_close(blast::hllc_flux(upstream, downstream, kGamma), euler_flux(downstream), 1e-14);
}

TEST_CASE("hllc: star state against the exact solver on Toro tests 1, 3, 4, 5", "[riemann][hllc]") {
  // S* (eq. 10.37) and p* (eq. 10.36) are the HLL averages over [S_L, S_R] with each wave
  // treated as a jump, not the exact star state: a rarefaction replaced by a jump at its head
  // speed pulls S* and p* down. Measured deviations: test 1 p* -20 %, S* -31 %; tests 3 and 4
  // p* -16 %, S* -16 %; test 5 (two shocks) p* -12 %, S* +4 %. Tolerances: 25 % on p* and
  // 35 % on S*, 6 % on S* for the two-shock test 5; the literal evaluation above pins the
  // formulas themselves.
  struct Case {
    RiemannState left, right;
    double velocity_tolerance;
  };
  for (const Case& c : {Case{kToro1Left, kToro1Right, 0.35}, Case{kToro3Left, kToro3Right, 0.35},
                        Case{kToro4Left, kToro4Right, 0.35}, Case{kToro5Left, kToro5Right, 0.06}}) {
    const StarState exact = blast::exact_star_state(c.left, c.right, kGamma);
    const StarState hllc = blast::hllc_star_state(c.left, c.right, kGamma);
    INFO("exact p* = " << exact.pressure << ", u* = " << exact.velocity
                       << "; HLLC p* = " << hllc.pressure << ", S* = " << hllc.velocity);
    CHECK(std::abs(hllc.pressure - exact.pressure) <= 0.25 * exact.pressure);
    CHECK(std::abs(hllc.velocity - exact.velocity) <=
          c.velocity_tolerance * std::abs(exact.velocity));
  }
}

TEST_CASE("hllc: finite, symmetric, positivity-preserving fluxes for strong rarefactions",
          "[riemann][hllc]") {
  // Toro test 2 and a vacuum-generating problem (the exact solution has p = 0 in the middle).
  // HLLC's momentum flux p* of eq. 10.36 is negative here (about -1.10 and -3.34): the fluxes
  // are finite and symmetric, and one Godunov step keeps density and pressure positive.
  for (const auto& [left, right] :
       {std::pair{kToro2Left, kToro2Right},
        std::pair{RiemannState{1.0, -5.0, 0.0, 0.4}, RiemannState{1.0, 5.0, 0.0, 0.4}}}) {
    INFO("u = " << left.normal_velocity << " / " << right.normal_velocity);
    const RiemannFlux flux = blast::hllc_flux(left, right, kGamma);
    REQUIRE(is_finite(flux));
    CHECK(flux.mass == Approx(0.0).margin(1e-14));
    CHECK(flux.tangential_momentum == Approx(0.0).margin(1e-14));
    CHECK(flux.energy == Approx(0.0).margin(1e-13));
    CHECK(blast::hllc_star_state(left, right, kGamma).velocity == Approx(0.0).margin(1e-14));
    const auto [min_density, min_pressure] = min_density_pressure_after_step(left, right);
    CHECK(min_density > 0.0);
    CHECK(min_pressure > 0.0);
  }
}

TEST_CASE("hllc: no NaN for tiny densities and pressures", "[riemann][hllc]") {
  const std::vector<std::pair<RiemannState, RiemannState>> problems{
      {{1e-300, 0.0, 0.0, 1e-300}, {1e-300, 0.0, 0.0, 1e-300}},
      {{1e-300, 1.0, 0.0, 1.0}, {1e-300, -1.0, 0.0, 1.0}},
      {{1e-300, -1.0, 0.0, 1e-300}, {1e-300, 1.0, 0.0, 1e-300}},
      {{1.0, 0.0, 0.0, 1.0}, {1e-300, 0.0, 0.0, 1e-300}},
      {{1e-320, 0.0, 0.0, 1e-3}, {1e-320, 0.0, 0.0, 1e-3}},
  };
  for (const auto& [left, right] : problems) {
    INFO("rho = " << left.density << " / " << right.density);
    CHECK(is_finite(blast::hllc_flux(left, right, kGamma)));
    const StarState star = blast::hllc_star_state(left, right, kGamma);
    CHECK(std::isfinite(star.pressure));
    CHECK(std::isfinite(star.velocity));
  }
}

TEST_CASE("hllc: consistency F(U, U) = F(U)", "[riemann][hllc]") {
  std::mt19937 generator(20240612);
  SECTION("bit for bit, on a binary grid of states") {
    // Every product in F(U) is exact on this grid, so the comparison does not depend on how the
    // compiler contracts a * b + c.
    std::uniform_int_distribution<int> positive(1, 64);
    std::uniform_int_distribution<int> signed_value(-40, 40);
    for (int i = 0; i < 5000; ++i) {
      const RiemannState q{positive(generator) / 8.0, signed_value(generator) / 8.0,
                           signed_value(generator) / 8.0, positive(generator) / 8.0};
      const RiemannFlux flux = blast::hllc_flux(q, q, kGamma);
      const RiemannFlux expected = euler_flux(q);
      CHECK(flux.mass == expected.mass);
      CHECK(flux.normal_momentum == expected.normal_momentum);
      CHECK(flux.tangential_momentum == expected.tangential_momentum);
      CHECK(flux.energy == expected.energy);
      CHECK(blast::hllc_star_state(q, q, kGamma).velocity == q.normal_velocity);
    }
  }
  SECTION("to rounding, for random states") {
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int i = 0; i < 5000; ++i) {
      const RiemannState q{std::exp(5.0 * unit(generator)), 10.0 * unit(generator),
                           10.0 * unit(generator), std::exp(5.0 * unit(generator))};
      const RiemannFlux flux = blast::hllc_flux(q, q, kGamma);
      const RiemannFlux expected = euler_flux(q);
      CHECK(flux.mass == Approx(expected.mass).epsilon(2e-15));
      CHECK(flux.normal_momentum == Approx(expected.normal_momentum).epsilon(2e-15));
      CHECK(flux.tangential_momentum == Approx(expected.tangential_momentum).epsilon(2e-15));
      CHECK(flux.energy == Approx(expected.energy).epsilon(2e-15));
    }
  }
}

TEST_CASE("hllc: the tangential velocity is advected with the mass flux", "[riemann][hllc]") {
  const RiemannState left{1.0, 0.0, 0.3, 1.0};
  const RiemannState right{0.125, 0.0, -0.7, 0.1};
  const RiemannFlux to_right = blast::hllc_flux(left, right, kGamma);  // S* > 0: left's u_t
  REQUIRE(to_right.mass > 0.0);
  CHECK(to_right.tangential_momentum == Approx(0.3 * to_right.mass).epsilon(1e-14));
  const RiemannFlux to_left = blast::hllc_flux(mirrored(right), mirrored(left), kGamma);
  REQUIRE(to_left.mass < 0.0);  // S* < 0: the upwind side is now the right one, u_t = 0.3
  CHECK(to_left.tangential_momentum == Approx(0.3 * to_left.mass).epsilon(1e-14));
  const RiemannFlux reversed =
      blast::hllc_flux({1.0, 0.0, 0.3, 0.1}, {0.125, 0.0, -0.7, 1.0}, kGamma);
  REQUIRE(reversed.mass < 0.0);
  CHECK(reversed.tangential_momentum == Approx(-0.7 * reversed.mass).epsilon(1e-14));
  // Supersonic flow: the upwind flux, u_t included.
  const RiemannFlux supersonic =
      blast::hllc_flux({1.0, 3.0, 0.3, 1.0}, {0.9, 3.1, -0.7, 0.9}, kGamma);
  CHECK(supersonic.tangential_momentum == Approx(0.3 * supersonic.mass).epsilon(1e-15));
}

TEST_CASE("hllc: strong symmetric collisions keep an ordered fan and a symmetric flux",
          "[riemann][hllc]") {
  // Two equal streams colliding at Mach M: the exact solution has u* = 0 and the flux is pure
  // pressure, p*. Without the guard the fan inverts from M ~ 3 on and HLLC returns F(U_L);
  // with the speeds from the exact p* the star flux is the exact shock's, p* itself.
  const double gamma = 1.4;
  const double sound = std::sqrt(gamma);
  for (double mach : {3.0, 10.0, 30.0}) {
    const blast::RiemannState left{1.0, mach * sound, 0.0, 1.0};
    const blast::RiemannState right{1.0, -mach * sound, 0.0, 1.0};
    const blast::RiemannFlux f = blast::hllc_flux(left, right, gamma);
    const blast::StarState exact = blast::exact_star_state(left, right, gamma);
    INFO("Mach " << mach << ": HLLC momentum flux " << f.normal_momentum << ", exact p* "
                 << exact.pressure);
    CHECK(std::abs(f.mass) <= 1e-12 * mach * sound);
    CHECK(std::abs(f.energy) <= 1e-12 * exact.pressure * mach * sound);
    CHECK(f.normal_momentum == Approx(exact.pressure).epsilon(1e-9));
  }
}
