// The compare files shipped in scenes/compare/ load, with every method scene they name, and the
// quadrant comparisons run every method on one quadrant (the report compares like with like).
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "compare/compare.hpp"

using namespace blast;

TEST_CASE("every shipped compare file loads with its scenes", "[compare]") {
  int count = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(BLAST_SOURCE_DIR "/scenes/compare")) {
    if (entry.path().extension() != ".toml") continue;
    INFO(entry.path().string());
    Compare c;
    REQUIRE_NOTHROW(c = load_compare(entry.path().string(), {}, {}, {}));
    CHECK(c.name == entry.path().stem().string());  // `blast compare NAME` finds it
    CHECK(c.scenes.size() == c.methods.size());
    CHECK(c.reference);
    const bool quadrant = c.name.ends_with("-quadrant");
    for (const auto& [method, scene] : c.scenes) {
      CHECK(scene.time.end_time == c.end_time);
      CHECK((scene.domain.symmetry == DomainSymmetry::quadrant) == quadrant);
    }
    ++count;
  }
  CHECK(count >= 4);
}
