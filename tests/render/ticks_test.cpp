// Ticks: nice steps (1, 2, 5 x 10^k) inside the range, decades on log axes, labels with just
// the digits the spacing needs.
#include "render/ticks.hpp"

#include <catch2/catch.hpp>

using namespace blast::render;

namespace {
std::vector<std::string> labels(const std::vector<Tick>& ticks) {
  std::vector<std::string> out;
  for (const auto& t : ticks) out.push_back(t.label);
  return out;
}
}  // namespace

TEST_CASE("linear ticks are nice numbers inside the range", "[render]") {
  CHECK(labels(linear_ticks(0.0, 1.0, 6)) ==
        std::vector<std::string>{"0.0", "0.2", "0.4", "0.6", "0.8", "1.0"});
  CHECK(labels(linear_ticks(0.125, 1.0, 5)) ==
        std::vector<std::string>{"0.2", "0.4", "0.6", "0.8", "1.0"});
  CHECK(labels(linear_ticks(-50.0, 50.0, 5)) ==
        std::vector<std::string>{"-40", "-20", "0", "20", "40"});
  CHECK(labels(linear_ticks(1.0e13, 2.1e13, 3)) ==
        std::vector<std::string>{"1.0e13", "1.5e13", "2.0e13"});
  CHECK(labels(linear_ticks(0.0, 3e-5, 4)) ==
        std::vector<std::string>{"0", "1e-5", "2e-5", "3e-5"});
  CHECK(linear_ticks(1.0, 1.0).empty());
}

TEST_CASE("log ticks fall on decades, with 2 and 5 on short ranges", "[render]") {
  CHECK(labels(log_ticks(1e-3, 10.0, 6)) ==
        std::vector<std::string>{"0.001", "0.01", "0.1", "1", "10"});
  CHECK(labels(log_ticks(1.0, 100.0, 6)) ==
        std::vector<std::string>{"1", "2", "5", "10", "20", "50", "100"});
  CHECK(labels(log_ticks(1e2, 1e14, 6)) ==
        std::vector<std::string>{"1e2", "1e4", "1e6", "1e8", "1e10", "1e12", "1e14"});
  CHECK(log_ticks(0.0, 1.0).empty());
}

TEST_CASE("numbers in titles are compact", "[render]") {
  CHECK(format_number(0.0001) == "1.000e-4");
  CHECK(format_number(0.2) == "0.2");
  CHECK(format_number(1500.0) == "1500");
  CHECK(format_number(2.11e13, 3) == "2.11e13");
}
