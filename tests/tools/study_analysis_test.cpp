// The study's conclusions from its points: the convergence fit and the Pareto front.
#include "study/study_analysis.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace blast;

TEST_CASE("the convergence fit recovers the order of a power law", "[study]") {
  const std::vector<double> dx{0.1, 0.05, 0.025, 0.0125};
  std::vector<double> error;
  for (double h : dx) error.push_back(3.0 * std::pow(h, 1.7));
  const auto fit = fit_convergence(dx, error);
  REQUIRE(fit);
  CHECK(fit->order == Approx(1.7).epsilon(1e-12));
  CHECK(fit->constant == Approx(3.0).epsilon(1e-12));
  CHECK(fit->points == 4);
}

TEST_CASE("the convergence fit skips failed points and needs two resolutions", "[study]") {
  const auto fit = fit_convergence({0.1, 0.05, 0.025}, {0.01, NAN, 0.0025});
  REQUIRE(fit);
  CHECK(fit->order == Approx(1.0).epsilon(1e-12));
  CHECK(fit->points == 2);
  CHECK_FALSE(fit_convergence({0.1, 0.05}, {0.01, NAN}));
  CHECK_FALSE(fit_convergence({0.1, 0.1}, {0.01, 0.02}));
}

TEST_CASE("the Pareto front keeps the points nothing beats in both cost and error",
          "[study]") {
  //                         0    1    2    3    4    5
  const std::vector<double> cost{1.0, 2.0, 3.0, 4.0, 0.5, 2.0};
  const std::vector<double> error{0.5, 0.6, 0.2, 0.1, NAN, 0.4};
  // 1 is beaten by 0 (cheaper and better), 5 beats 1; 4 failed.
  CHECK(pareto_front(cost, error) == std::vector<std::size_t>{0, 5, 2, 3});
}
