// `blast study` as a user meets it: a tiny study's files and their contents, convergence of the
// FVM on Sod, a failing point that does not stop the study, and study-file errors that name the
// file, the line and the key.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../blast_process.hpp"
#include "render/png_io.hpp"

namespace fs = std::filesystem;
using blast::test::BlastResult;
using blast::test::fresh_directory;
using blast::test::read;
using blast::test::read_csv;

namespace {

/// `blast ARGS` from the project root.
BlastResult run_blast(const std::string& arguments) {
  return blast::test::run_blast(arguments, {BLAST_SOURCE_DIR, {}});
}

fs::path write_study(const fs::path& dir, const std::string& text) {
  const fs::path path = dir / "study.toml";
  std::ofstream(path) << text;
  return path;
}

const std::string k_sod = "scene = \"" BLAST_SOURCE_DIR "/scenes/sod-x.toml\"\n";

}  // namespace

TEST_CASE("a tiny study writes study.csv, study.md and study.png with sane contents",
          "[study]") {
  const fs::path dir = fresh_directory("tiny");
  const fs::path study = write_study(dir, "[study]\nname = \"tiny\"\n" + k_sod +
                                              "methods = [\"fvm\"]\n"
                                              "resolutions = [0.02, 0.01]\n"
                                              "tube_rows = 4\n");
  const BlastResult r = run_blast("study " + study.string() + " --output " + dir.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("[1/2] fvm dx=0.02") && Catch::Contains("[2/2] fvm dx=0.01"));
  const fs::path out = dir / "tiny";
  const auto rows = read_csv(out / "study.csv");
  REQUIRE(rows.size() == 2);
  const long cells[] = {50 * 4, 100 * 4};  // sod-x is 1 long; tube_rows = 4 across
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& row = rows[k];
    CHECK(row.at("method") == "fvm");
    CHECK(row.at("status") == "ok");
    CHECK(std::stod(row.at("wall_s")) > 0.0);
    CHECK(std::stod(row.at("cpu_s")) > 0.0);
    CHECK(std::stod(row.at("peak_rss_mib")) > 1.0);
    CHECK(std::stol(row.at("steps")) > 10);
    CHECK(std::stol(row.at("cells")) == cells[k]);
    CHECK(std::stol(row.at("particles_max")) == 0);
    CHECK(std::stod(row.at("time")) == Approx(0.2));
    const double l1 = std::stod(row.at("density_l1"));
    CHECK(l1 > 0.0);
    CHECK(l1 < 0.05);  // Sod at 50 cells: about 1e-2
    CHECK(row.at("profile_l1").empty());
  }
  const std::string md = read(out / "study.md");
  CHECK_THAT(md, Catch::Contains("| fvm | 0.02 |") && Catch::Contains("| fvm | 0.01 |") &&
                     Catch::Contains("## Measured convergence order") &&
                     Catch::Contains("| fvm | 2 |") && Catch::Contains("## Pareto front") &&
                     Catch::Contains("](study.png)"));
  const blast::render::PngFile png = blast::render::read_png(out / "study.png");
  CHECK(png.image.width() == 900);
  CHECK(png.image.height() == 600);
  REQUIRE(png.find_text("study"));
  CHECK(*png.find_text("study") == "tiny");
  // The FVM curve is drawn in its colour.
  std::size_t fvm_pixels = 0;
  for (int y = 0; y < png.image.height(); ++y) {
    for (int x = 0; x < png.image.width(); ++x) {
      fvm_pixels += png.image.at(x, y) == blast::render::Rgba{31, 119, 180, 255} ? 1 : 0;
    }
  }
  CHECK(fvm_pixels > 50);
}

TEST_CASE("the FVM's Sod error falls with the cell size in a tiny study", "[study]") {
  const fs::path dir = fresh_directory("converge");
  const fs::path study = write_study(dir, "[study]\nname = \"converge\"\n" + k_sod +
                                              "methods = [\"fvm\"]\n"
                                              "resolutions = [0.02, 0.01, 0.005]\n"
                                              "tube_rows = 4\n");
  const BlastResult r = run_blast("study " + study.string() + " --output " + dir.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const auto rows = read_csv(dir / "converge" / "study.csv");
  REQUIRE(rows.size() == 3);
  std::vector<double> l1;
  for (const auto& row : rows) l1.push_back(std::stod(row.at("density_l1")));
  INFO("L1: " << l1[0] << ", " << l1[1] << ", " << l1[2]);
  // Near first order at the discontinuities: each halving of the cells cuts the error by ~1.9.
  CHECK(l1[1] < l1[0] / 1.5);
  CHECK(l1[2] < l1[1] / 1.5);
}

TEST_CASE("a point that fails is recorded and the study goes on", "[study]") {
  const fs::path dir = fresh_directory("failing");
  const fs::path study = write_study(dir, "[study]\nname = \"failing\"\n" + k_sod +
                                              "methods = [\"fvm\"]\n"
                                              "resolutions = [0.02]\n"
                                              "tube_rows = 4\n"
                                              "[[axis]]\n"
                                              "key = \"time.max_steps\"\n"
                                              "values = [3, 100000]\n");
  const BlastResult r = run_blast("study " + study.string() + " --output " + dir.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const auto rows = read_csv(dir / "failing" / "study.csv");
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].at("time.max_steps") == "3");
  CHECK_THAT(rows[0].at("status"), Catch::StartsWith("failed: stopped at step 3"));
  CHECK(rows[0].at("density_l1").empty());
  CHECK(rows[1].at("status") == "ok");
  CHECK(!rows[1].at("density_l1").empty());
  CHECK_THAT(read(dir / "failing" / "study.md"),
             Catch::Contains("## Points that did not complete") &&
                 Catch::Contains("fvm dx=0.02 time.max_steps=3: failed"));
}

TEST_CASE("study file errors name the file, the line and the key", "[study]") {
  const fs::path dir = fresh_directory("errors");
  SECTION("an unknown key") {
    const fs::path study = write_study(dir, "[study]\nname = \"bad\"\n" + k_sod +
                                                "methods = [\"fvm\"]\n"
                                                "resolutons = [0.02]\n");
    const BlastResult r = run_blast("study " + study.string());
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains(study.string() +
                                         ":5: [study] unknown key 'resolutons' (did you mean "
                                         "'resolutions'?)"));
  }
  SECTION("an unknown method") {
    const fs::path study = write_study(dir, "[study]\nname = \"bad\"\n" + k_sod +
                                                "methods = [\"fvm\", \"spg\"]\n"
                                                "resolutions = [0.02]\n");
    const BlastResult r = run_blast("study " + study.string());
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains(study.string() + ":4: [study] methods: unknown method "
                                                          "\"spg\""));
  }
  SECTION("an axis value the scene rejects, at the axis's line") {
    const fs::path study = write_study(dir, "[study]\nname = \"bad\"\n" + k_sod +
                                                "methods = [\"fvm\"]\n"
                                                "resolutions = [0.02]\n"
                                                "tube_rows = 4\n"
                                                "[[axis]]\n"
                                                "key = \"fvm.limiter\"\n"
                                                "values = [\"mc\", \"superbee\"]\n");
    const BlastResult r = run_blast("study " + study.string());
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains(study.string() + ":9: point fvm dx=0.02 "
                                                          "fvm.limiter=\"superbee\": --set "
                                                          "fvm.limiter=\"superbee\": [fvm]"));
    CHECK_THAT(r.output, !Catch::Contains("fvm.limiter=\"mc\":"));
  }
  SECTION("an axis key the scene does not know") {
    const fs::path study = write_study(dir, "[study]\nname = \"bad\"\n" + k_sod +
                                                "methods = [\"fvm\"]\n"
                                                "resolutions = [0.02]\n"
                                                "tube_rows = 4\n"
                                                "[[axis]]\n"
                                                "key = \"fvm.limitr\"\n"
                                                "values = [\"mc\"]\n");
    const BlastResult r = run_blast("study " + study.string());
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains(study.string() + ":9: point") &&
                             Catch::Contains("unknown key 'limitr' (did you mean 'limiter'?)"));
  }
}

// Every point of every shipped study must be a valid scene (`--list` builds them all): the
// blast-1kt-cost study's hybrid points took the FVM scene's growing domain, which the hybrid
// refuses, and the study stopped before its first point.
TEST_CASE("every shipped study file and each of its points load", "[study]") {
  for (const auto& entry : fs::directory_iterator(fs::path(BLAST_SOURCE_DIR) / "scenes" / "studies")) {
    if (entry.path().extension() != ".toml") continue;
    const BlastResult r = run_blast("study " + entry.path().string() + " --list");
    INFO(entry.path().string() << ":\n" << r.output);
    CHECK(r.exit_code == 0);
  }
}
