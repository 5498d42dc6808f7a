// The conservative deposit's fallback budget match (hybrid/budget_mixing.hpp): each cell a
// mixture of its SPH and FVM states, with the least-squares weights that give the FVM's totals.
#include "hybrid/budget_mixing.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

using namespace blast;
using namespace blast::hybrid;

namespace {

double specific_internal(const Conserved& c) {
  return (c.energy -
          0.5 * (c.momentum_x * c.momentum_x + c.momentum_y * c.momentum_y) / c.density) /
         c.density;
}

Conserved state(double density, double u, double v, double e) {
  return {density, density * u, density * v, density * (e + 0.5 * (u * u + v * v))};
}

constexpr MatchedTotals kAll = {true, true, true, true};

}  // namespace

TEST_CASE("the budget mixture gives the FVM's totals to round-off and keeps every cell physical",
          "[hybrid]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto log_uniform = [&](double low, double high) { return low * std::pow(high / low, unit(rng)); };
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Conserved> sph, fvm;
    for (int n = 0; n < 300; ++n) {
      const Conserved s = state(log_uniform(1e-3, 10.0), 10.0 * unit(rng) - 5.0,
                                10.0 * unit(rng) - 5.0, log_uniform(1e-4, 10.0));
      sph.push_back(s);
      // A third of the cells agree (the quiet gas); the others differ by up to 10x in density,
      // with other velocities and energies (a shock one cell apart, near-vacuum).
      fvm.push_back(n % 3 == 0 ? s
                               : state(s.density * log_uniform(0.1, 10.0), 10.0 * unit(rng) - 5.0,
                                       10.0 * unit(rng) - 5.0, log_uniform(1e-4, 10.0)));
    }
    bool converged = false;
    const std::vector<double> weights = budget_mixing_weights(sph, fvm, kAll, &converged);
    CHECK(converged);
    const std::vector<Conserved> mixed = mix_to_fvm_budget(sph, fvm, kAll);
    for (double Conserved::*q : {&Conserved::density, &Conserved::momentum_x,
                                 &Conserved::momentum_y, &Conserved::energy}) {
      double target = 0.0, total = 0.0, size = 0.0;
      for (std::size_t n = 0; n < fvm.size(); ++n) {
        target += fvm[n].*q, total += mixed[n].*q, size += std::abs(fvm[n].*q);
      }
      CHECK(std::abs(total - target) <= 1e-14 * size);
    }
    // Smaller than the trivial solution, the FVM's own states (all weights 1), which would
    // pass every check below.
    double squares = 0.0;
    for (const double w : weights) squares += w * w;
    CHECK(squares < 0.5 * 200.0);
    for (std::size_t n = 0; n < sph.size(); ++n) {
      INFO("trial " << trial << ", cell " << n);
      CHECK(weights[n] >= 0.0);
      CHECK(weights[n] <= 1.0);
      if (n % 3 == 0) {
        // Agreeing states are not touched, bit for bit.
        CHECK(mixed[n].density == sph[n].density);
        CHECK(mixed[n].energy == sph[n].energy);
        continue;
      }
      // The mixture's bound: the specific internal energy of a mixture of two states is at
      // least the smaller of theirs (rho e is concave in the conserved variables).
      CHECK(mixed[n].density > 0.0);
      CHECK(specific_internal(mixed[n]) >=
            (1.0 - 1e-9) * std::min(specific_internal(sph[n]), specific_internal(fvm[n])));
    }
  }
}

TEST_CASE("the budget mixture's weights are the least-squares ones", "[hybrid]") {
  // Mass alone matched, cell differences d = (1, -1, 2) x 0.1 (the other quantities agree):
  // min sum lambda^2 with sum lambda d = sum d = 0.2 and 0 <= lambda <= 1 is lambda = clamp(mu d)
  // with mu (1 + 4) 0.1 = 2 (the second cell, of the wrong sign, at 0): (0.4, 0, 0.8).
  std::vector<Conserved> sph, fvm;
  const double difference[] = {0.1, -0.1, 0.2};
  for (double d : difference) {
    sph.push_back(state(1.0, 0.3, -0.2, 2.0));
    Conserved f = sph.back();
    f.density += d;
    fvm.push_back(f);
  }
  const std::vector<double> weights =
      budget_mixing_weights(sph, fvm, MatchedTotals{true, false, false, false});
  CHECK(weights[0] == Approx(0.4).margin(1e-12));
  CHECK(weights[1] == Approx(0.0).margin(1e-12));
  CHECK(weights[2] == Approx(0.8).margin(1e-12));
  // Equal totals need nothing.
  CHECK(budget_mixing_weights(sph, sph, kAll) == std::vector<double>(3, 0.0));
}

TEST_CASE("the budget mixture leaves an unmatched total to the mixture", "[hybrid]") {
  // As at a reflecting side, whose normal momentum's budget is not matched: 60 cells differ by a
  // few per cent, mass and energy are matched by mixing them, and their x-momentum total follows
  // the mixture without being forced to the FVM's; cells that agree are left alone.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Conserved> sph, fvm;
  for (int n = 0; n < 80; ++n) {
    sph.push_back(state(1.0 + 0.5 * unit(rng), unit(rng), unit(rng), 1.0 + 0.5 * unit(rng)));
    const Conserved s = sph.back();
    const double u = s.momentum_x / s.density, v = s.momentum_y / s.density;
    fvm.push_back(n < 60
                      ? state(s.density * (1.0 + 0.05 * unit(rng)), u + 0.1 * unit(rng),
                              v + 0.1 * unit(rng), specific_internal(s) * (1.0 + 0.05 * unit(rng)))
                      : s);
  }
  const MatchedTotals no_x = {true, false, true, true};
  const std::vector<double> weights = budget_mixing_weights(sph, fvm, no_x);
  const std::vector<Conserved> mixed = mix_to_fvm_budget(sph, fvm, no_x);
  double totals[4] = {}, fvm_totals[4] = {};
  for (std::size_t n = 0; n < sph.size(); ++n) {
    const double m[4] = {mixed[n].density, mixed[n].momentum_x, mixed[n].momentum_y,
                         mixed[n].energy};
    const double f[4] = {fvm[n].density, fvm[n].momentum_x, fvm[n].momentum_y, fvm[n].energy};
    for (int q = 0; q < 4; ++q) totals[q] += m[q], fvm_totals[q] += f[q];
  }
  CHECK(totals[0] == Approx(fvm_totals[0]).epsilon(1e-14));
  CHECK(totals[2] == Approx(fvm_totals[2]).margin(1e-13));
  CHECK(totals[3] == Approx(fvm_totals[3]).epsilon(1e-14));
  CHECK(std::abs(totals[1] - fvm_totals[1]) > 1e-6);
  double largest = 0.0;
  for (std::size_t n = 0; n < 60; ++n) largest = std::max(largest, weights[n]);
  CHECK(largest < 1.0);
  for (std::size_t n = 60; n < sph.size(); ++n) CHECK(weights[n] == 0.0);
}
