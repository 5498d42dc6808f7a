// The GSPH pair interaction: exact antisymmetry (swapping i and j negates every output bit for
// bit, the property behind round-off conservation), the limiter, and the pair force against the
// formulas of Eqs. 17-18 evaluated by hand.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "riemann/exact.hpp"
#include "sph/gsph_pair.hpp"
#include "sph/kernels.hpp"

using namespace blast;
using namespace blast::sph;

namespace {

PairParticle random_particle(std::mt19937& rng, double x, double y) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), positive(0.2, 2.0);
  PairParticle p{};
  p.x = x, p.y = y;
  p.vx = u(rng), p.vy = u(rng);
  p.density = positive(rng), p.pressure = positive(rng);
  p.sound_speed = std::sqrt(1.4 * p.pressure / p.density);
  p.energy = p.pressure / (0.4 * p.density);
  p.h = 0.1 * positive(rng);
  p.div_v = u(rng);
  p.grad_rho_x = u(rng), p.grad_rho_y = u(rng), p.grad_p_x = u(rng), p.grad_p_y = u(rng);
  p.grad_vx_x = u(rng), p.grad_vx_y = u(rng), p.grad_vy_x = u(rng), p.grad_vy_y = u(rng);
  return p;
}

}  // namespace

TEST_CASE("swapping the particles of a pair negates the exchange bit for bit", "[sph][pair]") {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> offset(-0.25, 0.25);
  int evaluated = 0;
  for (auto monotonicity :
       {SphMonotonicity::first_order, SphMonotonicity::i02, SphMonotonicity::iwin}) {
    for (auto interpolation : {SphInterpolation::delta, SphInterpolation::linear}) {
      for (auto riemann : {RiemannSolverKind::exact, RiemannSolverKind::hllc}) {
        PairScheme scheme;
        scheme.monotonicity = monotonicity;
        scheme.interpolation = interpolation;
        scheme.riemann = riemann;
        scheme.dt = 0.01;
        for (int trial = 0; trial < 300; ++trial) {
          const PairParticle a = random_particle(rng, 0.3, -0.2);
          const PairParticle b = random_particle(rng, 0.3 + offset(rng), -0.2 + offset(rng));
          INFO("monotonicity " << static_cast<int>(monotonicity) << " interpolation "
                               << static_cast<int>(interpolation) << " hllc "
                               << (riemann == RiemannSolverKind::hllc));
          const PairExchange ab = gsph_pair<GaussianKernel>(a, b, scheme);
          const PairExchange ba = gsph_pair<GaussianKernel>(b, a, scheme);
          REQUIRE(ab.force_x == -ba.force_x);
          REQUIRE(ab.force_y == -ba.force_y);
          REQUIRE(ab.work == -ba.work);
          REQUIRE(ab.heat == -ba.heat);
          const PairExchange cubic = gsph_pair<CubicSplineKernel>(a, b, scheme);
          const PairExchange cubic_swapped = gsph_pair<CubicSplineKernel>(b, a, scheme);
          REQUIRE(cubic.force_x == -cubic_swapped.force_x);
          REQUIRE(cubic.work == -cubic_swapped.work);
          evaluated += ab.force_x != 0.0;
        }
      }
    }
  }
  CHECK(evaluated > 3000);  // most pairs were within the kernel support
}

TEST_CASE("the IwIn limiter keeps agreeing slopes and drops extrema", "[sph][pair]") {
  CHECK(iwin_limit(1.0, 0.5, 0.7) == 0.5);      // |b| smallest
  CHECK(iwin_limit(0.2, 1.0, 0.9) == 0.4);      // 2|a| smallest
  CHECK(iwin_limit(-1.0, -3.0, -0.1) == -0.2);  // 2|c| smallest, sign kept
  CHECK(iwin_limit(1.0, -0.5, 0.7) == 0.0);     // signs differ: extremum, first order
  CHECK(iwin_limit(0.0, 0.5, 0.7) == 0.0);
  // Linear data: the slope that matches the jump survives unchanged.
  const PairSlopes linear = iwin_slopes({2.0, -1.0, 0.5}, 0.2, -0.1, 0.05, 0.1);
  CHECK(linear.density == Approx(2.0));
  CHECK(linear.pressure == Approx(-1.0));
  CHECK(linear.velocity == Approx(0.5));
}

TEST_CASE("first-order pair force is p* (grad W(h_i) / rho_i^2 + grad W(h_j) / rho_j^2)",
          "[sph][pair]") {
  std::mt19937 rng(5);
  PairParticle i = random_particle(rng, 0.1, 0.0);
  PairParticle j = random_particle(rng, 0.0, 0.05);
  PairScheme scheme;
  scheme.monotonicity = SphMonotonicity::first_order;
  scheme.interpolation = SphInterpolation::delta;
  scheme.g1 = scheme.g2 = 0.0;
  const PairExchange x = gsph_pair<GaussianKernel>(i, j, scheme);

  const double dx = i.x - j.x, dy = i.y - j.y, r = std::hypot(dx, dy);
  const double ex = dx / r, ey = dy / r;
  const StarState star = exact_star_state({j.density, j.vx * ex + j.vy * ey, 0.0, j.pressure},
                                          {i.density, i.vx * ex + i.vy * ey, 0.0, i.pressure}, 1.4);
  const double f_i = GaussianKernel::eval(r * r, 1.0 / i.h).f;
  const double f_j = GaussianKernel::eval(r * r, 1.0 / j.h).f;
  const double g = f_i / (i.density * i.density) + f_j / (j.density * j.density);
  CHECK(x.force_x == Approx(star.pressure * g * dx).epsilon(1e-12));
  CHECK(x.force_y == Approx(star.pressure * g * dy).epsilon(1e-12));
  CHECK(x.work == Approx(star.pressure * star.velocity * g * r).epsilon(1e-12));
  CHECK(x.heat == 0.0);
}

TEST_CASE("conduction flows from hot to cold and vanishes for diverging cold flow", "[sph][pair]") {
  PairParticle hot{}, cold{};
  for (PairParticle* p : {&hot, &cold}) {
    p->density = 1.0, p->pressure = 1.0, p->sound_speed = std::sqrt(1.4), p->h = 0.1;
  }
  hot.energy = 3.0, cold.energy = 2.5;
  cold.x = 0.1;
  PairScheme scheme;
  const PairExchange x = gsph_pair<GaussianKernel>(hot, cold, scheme);
  CHECK(x.heat < 0.0);  // de_hot/dt += m_cold heat: the hot particle cools
  scheme.g1 = 0.0;
  hot.div_v = cold.div_v = 0.5;  // diverging: the g2 term is off
  CHECK(gsph_pair<GaussianKernel>(hot, cold, scheme).heat == 0.0);
  hot.div_v = cold.div_v = -0.5;  // converging: on
  CHECK(gsph_pair<GaussianKernel>(hot, cold, scheme).heat < 0.0);
}

TEST_CASE("uniform gas: the Riemann problem returns the particle state", "[sph][pair]") {
  PairParticle a{}, b{};
  for (PairParticle* p : {&a, &b}) {
    p->density = 1.3, p->pressure = 0.7, p->vx = 0.2, p->vy = -0.4, p->h = 0.1;
    p->sound_speed = std::sqrt(1.4 * 0.7 / 1.3);
  }
  b.x = 0.07, b.y = 0.03;
  PairScheme scheme;
  const PairExchange x = gsph_pair<GaussianKernel>(a, b, scheme);
  const double r2 = 0.07 * 0.07 + 0.03 * 0.03;
  const double g = 2.0 / (1.3 * 1.3) * GaussianKernel::eval(r2, 10.0).f;  // V^2 = 1/rho^2
  CHECK(x.force_x == Approx(0.7 * g * (-0.07)).epsilon(1e-13));
  CHECK(x.fallback == false);
}
