// The batched exact Riemann solver of the pair loop (pair_riemann.hpp) against the FVM's exact
// solver (Toro's iteration, riemann/exact.cpp): the same star states to the iteration's
// tolerance over smooth, shock, rarefaction and near-vacuum data; the vacuum cases handed over
// unchanged; a problem's answer independent of the other problems in its batch; the inline
// log against std::log; and the batched HLLC star states (pair_hllc.hpp) against hllc.cpp's.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "riemann/exact.hpp"
#include "riemann/hllc.hpp"
#include "sph/fast_exp.hpp"
#include "sph/fast_log.hpp"
#include "sph/pair_hllc.hpp"
#include "sph/pair_riemann.hpp"

using namespace blast;
using namespace blast::sph;

namespace {

struct Problem {
  RiemannState left, right;
};

/// Random problems: pressures and densities over six decades, velocities up to a few sound
/// speeds, so that every branch (two shocks, two rarefactions, mixed, TRRS / TSRS / PVRS guesses)
/// and near-vacuum data occur; plus small perturbations of one state, as between neighbours.
std::vector<Problem> random_problems(int count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> decades(-3.0, 3.0), unit(-1.0, 1.0);
  std::vector<Problem> out;
  for (int k = 0; k < count; ++k) {
    Problem p;
    if (k % 2 == 0) {
      p.left = {std::pow(10.0, decades(rng)), 3.0 * unit(rng), 0.0, std::pow(10.0, decades(rng))};
      p.right = {std::pow(10.0, decades(rng)), 3.0 * unit(rng), 0.0, std::pow(10.0, decades(rng))};
    } else {
      const double rho = std::pow(10.0, decades(rng)), pressure = std::pow(10.0, decades(rng));
      const double c = std::sqrt(1.4 * pressure / rho);
      p.left = {rho, 0.05 * c * unit(rng), 0.0, pressure};
      p.right = {rho * (1.0 + 0.1 * unit(rng)), 0.05 * c * unit(rng), 0.0,
                 pressure * (1.0 + 0.1 * unit(rng))};
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace

TEST_CASE("the pair solver's star states are the exact solver's to its tolerance",
          "[sph][riemann]") {
  for (double gamma : {1.4, 5.0 / 3.0, 1.1}) {
    const GammaConstants g(gamma);
    int compared = 0;
    for (const Problem& p : random_problems(4000, 7)) {
      const StarState exact = exact_star_state(p.left, p.right, gamma);
      const StarState fast = pair_exact_star_state(p.left, p.right, g);
      INFO("gamma " << gamma << " left (" << p.left.density << ", " << p.left.normal_velocity
                    << ", " << p.left.pressure << ") right (" << p.right.density << ", "
                    << p.right.normal_velocity << ", " << p.right.pressure << ")");
      if (exact.pressure == 0.0) {  // vacuum: handed to the exact solver, same answer
        REQUIRE(fast.pressure == exact.pressure);
        REQUIRE(fast.velocity == exact.velocity);
        continue;
      }
      ++compared;
      // exact.cpp stops on a relative change below 1e-12, the pair solver one step after a
      // change below 1e-6, of a quadratically converging iteration: each is within about 1e-12
      // of the root (measured: at most 7.6e-13 apart in p, 6.2e-14 in u* relative to the
      // speeds; 1.0e-12 and 4.1e-13 when both stopped on 1e-12).
      REQUIRE(std::abs(fast.pressure - exact.pressure) <= 2e-12 * exact.pressure);
      const double speed = std::abs(p.left.normal_velocity) + std::abs(p.right.normal_velocity) +
                           std::sqrt(gamma * p.left.pressure / p.left.density) +
                           std::sqrt(gamma * p.right.pressure / p.right.density);
      REQUIRE(std::abs(fast.velocity - exact.velocity) <= 2e-12 * speed);
    }
    CHECK(compared > 3500);
  }
}

TEST_CASE("a problem's answer does not depend on the rest of its batch", "[sph][riemann]") {
  const GammaConstants g(1.4);
  const std::vector<Problem> problems = random_problems(999, 11);
  PairRiemannBatch all, reversed;
  for (const Problem& p : problems) (void)all.add(p.left, p.right);
  for (auto it = problems.rbegin(); it != problems.rend(); ++it) {
    (void)reversed.add(it->left, it->right);
  }
  all.solve(g);
  reversed.solve(g);
  for (std::size_t k = 0; k < problems.size(); ++k) {
    const StarState one = pair_exact_star_state(problems[k].left, problems[k].right, g);
    const StarState a = all.star(k), b = reversed.star(problems.size() - 1 - k);
    REQUIRE(a.pressure == one.pressure);
    REQUIRE(a.velocity == one.velocity);
    REQUIRE(b.pressure == one.pressure);
    REQUIRE(b.velocity == one.velocity);
  }
  all.clear();
  CHECK(all.size() == 0);
}

TEST_CASE("log_positive_normal agrees with std::log to about one ulp", "[sph][riemann]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> exponent(-300.0, 300.0), near_one(0.5, 2.0);
  double worst = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double x = k % 2 ? std::pow(10.0, exponent(rng)) : near_one(rng);
    const double exact = std::log(x);
    if (exact == 0.0) continue;
    worst = std::max(worst, std::abs(log_positive_normal(x) - exact) / std::abs(exact));
  }
  CHECK(worst < 4.5e-16);  // 2 ulp
  CHECK(log_positive_normal(1.0) == 0.0);
  CHECK(log_positive_normal(2.0) == Approx(std::log(2.0)).epsilon(1e-16));
}

TEST_CASE("exp_clamped agrees with std::exp on both signs and clamps", "[sph][riemann]") {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> x(-690.0, 690.0);
  double worst = 0.0;
  for (int k = 0; k < 100000; ++k) {
    const double v = x(rng), exact = std::exp(v);
    worst = std::max(worst, std::abs(exp_clamped(v) - exact) / exact);
  }
  CHECK(worst < 4.5e-16);
  CHECK(exp_clamped(0.0) == 1.0);
  CHECK(std::isfinite(exp_clamped(1000.0)));
  CHECK(exp_clamped(-1000.0) > 0.0);
}

TEST_CASE("the batched HLLC star states are hllc_star_state's, bit for bit", "[sph][riemann]") {
  // Every path: PVRS, TSRS and TRRS estimates, inverted fans (strong collisions: hllc.cpp
  // recomputes the speeds from the exact p*), equal states, near-vacuum data; in batches of odd
  // sizes, so that chunks end part-full.
  std::vector<Problem> problems = random_problems(5000, 11);
  for (double speed : {5.0, 20.0, 100.0}) {  // symmetric and asymmetric collisions
    problems.push_back({{1.0, speed, 0.0, 1.0}, {1.0, -speed, 0.0, 1.0}});
    problems.push_back({{1.0, speed, 0.0, 1.0}, {0.125, -0.3 * speed, 0.0, 0.1}});
  }
  problems.push_back({{0.7, 0.2, 0.0, 2.0}, {0.7, 0.2, 0.0, 2.0}});
  for (double gamma : {1.4, 5.0 / 3.0, 1.1}) {
    for (std::size_t batch : {std::size_t{1}, std::size_t{63}, std::size_t{65}, problems.size()}) {
      std::vector<double> rho_l, u_l, p_l, rho_r, u_r, p_r;
      for (std::size_t k = 0; k < batch; ++k) {
        const Problem& p = problems[k];
        rho_l.push_back(p.left.density), u_l.push_back(p.left.normal_velocity);
        p_l.push_back(p.left.pressure), rho_r.push_back(p.right.density);
        u_r.push_back(p.right.normal_velocity), p_r.push_back(p.right.pressure);
      }
      std::vector<double> star_p(batch), star_u(batch);
      hllc_star_states({rho_l.data(), u_l.data(), p_l.data(), rho_r.data(), u_r.data(),
                        p_r.data()},
                       static_cast<long>(batch), gamma, star_p.data(), star_u.data());
      long differ = 0;
      for (std::size_t k = 0; k < batch; ++k) {
        const StarState reference = hllc_star_state(problems[k].left, problems[k].right, gamma);
        differ += (reference.pressure != star_p[k]) | (reference.velocity != star_u[k]);
      }
      INFO("gamma " << gamma << ", batch " << batch);
      CHECK(differ == 0);
    }
  }
}
