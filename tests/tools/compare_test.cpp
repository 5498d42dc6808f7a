// `blast compare` as a user meets it: a tiny comparison (the Sedov scenes, coarse, to t = 0.02)
// writes every report file; its speed-ups are the ratios of the probes' wall times and its
// errors are what the probes and the reference give; --reuse keeps complete runs of the same
// scene and re-runs a changed one; a bad compare file is reported at its file, line and key,
// and an unwritable output folder is refused before anything runs.
#include <catch2/catch.hpp>
#include <cmath>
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

namespace {

/// `blast ARGS` from the project root, on one OpenMP thread.
BlastResult run_blast(const std::string& arguments) {
  return blast::test::run_blast(arguments, {BLAST_SOURCE_DIR, {{"OMP_NUM_THREADS", "1"}}});
}

using Row = blast::test::CsvRow;
using blast::test::read_csv;

bool same_time(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(a, b); }

/// The value of `column` in the row of `rows` whose `time` is t.
double at_time(const std::vector<Row>& rows, double t, const std::string& column,
               const std::string& time_column = "time") {
  for (const Row& r : rows) {
    if (same_time(std::stod(r.at(time_column)), t)) return std::stod(r.at(column));
  }
  FAIL("no row at t = " << t);
  return NAN;
}

/// The Sedov scenes, coarse: 32^2 FVM cells, 625 SPH particles, a 16^2 hybrid.
std::string tiny_compare(const std::string& extra = "") {
  return "[compare]\n"
         "name = \"tiny\"\n"
         "methods = [\"fvm\", \"sph\", \"hybrid\", \"reference\"]\n"
         "fvm = \"" BLAST_SOURCE_DIR "/scenes/sedov.toml\"\n"
         "sph = \"" BLAST_SOURCE_DIR "/scenes/sedov-sph.toml\"\n"
         "hybrid = \"" BLAST_SOURCE_DIR "/scenes/sedov-hybrid.toml\"\n"
         "times = [0.01, 0.02, 0.05]\n"
         "end = 0.02\n"
         "fvm_set = [\"domain.cell_size=0.03125\"]\n"
         "sph_set = [\"domain.cell_size=0.04\"]\n"
         "hybrid_set = [\"domain.cell_size=0.0625\"]\n"
         "reference_cells = 400\n"
         "curve_samples = 4\n"
         "probe_every_steps = 1\n" +
         extra;
}

fs::path write_compare(const fs::path& dir, const std::string& text) {
  const fs::path path = dir / "compare.toml";
  std::ofstream(path) << text;
  return path;
}

const char* const k_methods[] = {"fvm", "sph", "hybrid"};

}  // namespace

TEST_CASE("a tiny comparison writes its report, and its numbers are the probes' and the "
          "reference's",
          "[compare]") {
  const fs::path dir = fresh_directory("tiny");
  const fs::path file = write_compare(dir, tiny_compare());
  const BlastResult r = run_blast("compare " + file.string() + " --output " + dir.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("[1/4] fvm") && Catch::Contains("[3/4] hybrid") &&
                           Catch::Contains("[4/4] reference") && Catch::Contains("ETA"));
  const fs::path out = dir / "compare-tiny";
  for (const char* name :
       {"report.md", "compare.toml", "runtime.csv", "runtime.png", "speedup.csv", "speedup.png",
        "peak_density.csv", "peak_density.png", "shock_radius.csv", "shock_radius.png",
        "errors.csv", "lineout_0_10000us.csv", "lineout_0_10000us.png", "lineout_1_20000us.csv",
        "lineout_1_20000us.png", "reference/summary.csv", "reference/inputs.txt"}) {
    INFO(name);
    CHECK(fs::is_regular_file(out / name));
  }
  std::map<std::string, std::vector<Row>> probes;
  const std::map<std::string, std::string> scene_of{
      {"fvm", "sedov"}, {"sph", "sedov-sph"}, {"hybrid", "sedov-hybrid"}};
  for (const char* m : k_methods) probes[m] = read_csv(out / "runs" / scene_of.at(m) / "probes.csv");
  const double times[] = {0.01, 0.02};  // 0.05 is after the end

  std::vector<std::string> columns;
  const auto runtime = read_csv(out / "runtime.csv", &columns);
  CHECK(columns == std::vector<std::string>{"method", "time", "wall_seconds"});
  for (const char* m : k_methods) {
    std::size_t rows = 0;
    for (const Row& row : runtime) rows += row.at("method") == m ? 1 : 0;
    CHECK(rows == probes[m].size());
  }

  // Speed-ups: the ratio of the wall times of probes.csv at the same simulated time.
  const auto speedup = read_csv(out / "speedup.csv", &columns);
  CHECK(columns ==
        std::vector<std::string>{"time", "hybrid_over_sph", "fvm_over_sph", "hybrid_over_fvm"});
  CHECK(speedup.size() == 4);  // 0.005, 0.01, 0.015, 0.02
  for (double t : times) {
    const double sph = at_time(probes["sph"], t, "wall_seconds");
    const double fvm = at_time(probes["fvm"], t, "wall_seconds");
    const double hybrid = at_time(probes["hybrid"], t, "wall_seconds");
    CHECK(at_time(speedup, t, "hybrid_over_sph") == Approx(sph / hybrid).epsilon(1e-8));
    CHECK(at_time(speedup, t, "fvm_over_sph") == Approx(sph / fvm).epsilon(1e-8));
    CHECK(at_time(speedup, t, "hybrid_over_fvm") == Approx(fvm / hybrid).epsilon(1e-8));
  }

  // Errors: the probes' shock radius and peak density against the reference's, relative.
  const auto reference = read_csv(out / "reference" / "summary.csv");
  const auto errors = read_csv(out / "errors.csv", &columns);
  CHECK(columns == std::vector<std::string>{"time", "method", "shock_radius",
                                            "reference_shock_radius", "shock_radius_error",
                                            "peak_density", "reference_peak_density",
                                            "peak_density_error", "sedov_shock_radius"});
  REQUIRE(errors.size() == 2 * 3);
  for (const Row& row : errors) {
    const double t = std::stod(row.at("time"));
    const std::string& m = row.at("method");
    INFO(m << " at " << t);
    const double radius = at_time(probes[m], t, "shock_radius");
    const double peak = at_time(probes[m], t, "peak_density");
    const double ref_radius = at_time(reference, t, "shock_radius");
    const double ref_peak = at_time(reference, t, "peak_density");
    CHECK(radius > 0.05);  // the shock is at about 0.1 and 0.14
    CHECK(std::stod(row.at("shock_radius")) == Approx(radius).epsilon(1e-8));
    CHECK(std::stod(row.at("reference_shock_radius")) == Approx(ref_radius).epsilon(1e-8));
    CHECK(std::stod(row.at("shock_radius_error")) ==
          Approx((radius - ref_radius) / ref_radius).epsilon(1e-7).margin(1e-9));
    CHECK(std::stod(row.at("peak_density_error")) ==
          Approx((peak - ref_peak) / ref_peak).epsilon(1e-7).margin(1e-9));
    // A sanity bound only: 625 SPH particles put the t = 0.01 shell 46 % out.
    CHECK(std::abs(std::stod(row.at("shock_radius_error"))) < 0.6);
  }

  // A lineout holds every method and the reference.
  const auto lineout = read_csv(out / "lineout_1_20000us.csv", &columns);
  CHECK(columns == std::vector<std::string>{"series", "radius", "density"});
  std::map<std::string, int> series;
  for (const Row& row : lineout) ++series[row.at("series")];
  for (const char* s : {"fvm", "sph", "hybrid", "reference", "sedov-taylor"}) {
    INFO(s);
    CHECK(series[s] > 3);
  }
  const auto png = blast::render::read_png(out / "lineout_1_20000us.png");
  CHECK(png.image.width() == 900);
  REQUIRE(png.find_text("compare"));
  CHECK(*png.find_text("compare") == "tiny");

  const std::string md = read(out / "report.md");
  CHECK_THAT(md, Catch::Contains("## Wall time") && Catch::Contains("## Speed-up") &&
                     Catch::Contains("## Shock radius") && Catch::Contains("## Peak density") &&
                     Catch::Contains("Sedov-Taylor against the radial reference") &&
                     Catch::Contains("](speedup.png)"));

  SECTION("--reuse keeps the complete runs and re-runs a changed scene") {
    const BlastResult again = run_blast("compare " + file.string() + " --output " + dir.string() +
                                        " --reuse --set fvm:fvm.cfl=0.5");
    INFO(again.output);
    REQUIRE(again.exit_code == 0);
    CHECK_THAT(again.output, Catch::Contains("sph: ") && Catch::Contains("(reused: a complete run"));
    CHECK_THAT(again.output, Catch::Contains("(not reused: its scene.toml differs"));
    CHECK_THAT(again.output, Catch::Contains("reference: radial solver") &&
                                 Catch::Contains("(reused)"));
    CHECK_THAT(read(out / "runs" / "sedov" / "scene.toml"), Catch::Contains("cfl = 0.5"));
  }
}

TEST_CASE("compare file errors name the file, the line and the key, and nothing runs", "[compare]") {
  const fs::path dir = fresh_directory("errors");
  const fs::path file = write_compare(
      dir, "[compare]\nname = \"bad\"\nmethods = [\"fvm\", \"sphh\"]\nfvm = \"" BLAST_SOURCE_DIR
           "/scenes/sedov.toml\"\ntimes = [0.01]\ntmes = [0.02]\n");
  const BlastResult r = run_blast("compare " + file.string() + " --output " + dir.string());
  INFO(r.output);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains(file.string() + ":3: [compare] methods: unknown method "
                                                       "\"sphh\""));
  CHECK_THAT(r.output, Catch::Contains(file.string() + ":6: [compare] unknown key 'tmes'") &&
                           Catch::Contains("did you mean 'times'"));
  CHECK_FALSE(fs::exists(dir / "compare-bad"));

  // A bad scene override is named by its --set, at the method it was for.
  const fs::path good = write_compare(dir, tiny_compare());
  const BlastResult s = run_blast("compare " + good.string() + " --output " + dir.string() +
                                  " --set sph:sph.kernel_factr=1.5");
  INFO(s.output);
  CHECK(s.exit_code == 2);
  CHECK_THAT(s.output, Catch::Contains("[compare] sph scene: --set sph.kernel_factr=1.5"));
  CHECK_FALSE(fs::exists(dir / "compare-tiny"));

  // The reference alone has no scene to take its charge from (this ended in an uncaught
  // std::invalid_argument before it was checked here).
  const BlastResult alone = run_blast("compare " + good.string() + " --output " + dir.string() +
                                      " --set 'compare.methods=[\"reference\"]'");
  INFO(alone.output);
  CHECK(alone.exit_code == 2);
  CHECK_THAT(alone.output, Catch::Contains("methods = [\"reference\"] alone") &&
                               Catch::Contains("name at least one of fvm, sph, hybrid"));
  CHECK_FALSE(fs::exists(dir / "compare-tiny"));
}

TEST_CASE("an unwritable report folder is refused before anything runs", "[compare]") {
  const fs::path dir = fresh_directory("unwritable");
  std::ofstream(dir / "a-file") << "not a folder\n";
  const fs::path file = write_compare(dir, tiny_compare());
  const BlastResult r =
      run_blast("compare " + file.string() + " --output " + (dir / "a-file").string());
  INFO(r.output);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.output, Catch::Contains("cannot create the report folder"));
  CHECK_THAT(r.output, !Catch::Contains("[1/4]"));
}
