// The points of a study: the product of methods, resolutions and the axes that apply, and the
// overrides that make each point's scene.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "study/study.hpp"

using namespace blast;
namespace fs = std::filesystem;

TEST_CASE("study points: methods x resolutions x the axes of each method", "[study]") {
  const fs::path dir = fs::temp_directory_path() / "blast-study-points-test";
  fs::create_directories(dir);
  const fs::path path = dir / "points.toml";
  std::ofstream(path) << "[study]\nname = \"points\"\n"
                         "scene = \"" BLAST_SOURCE_DIR "/scenes/sod-x.toml\"\n"
                         "methods = [\"fvm\", \"sph\"]\n"
                         "resolutions = [0.02, 0.01]\n"
                         "sph_resolutions = [0.01]\n"
                         "tube_rows = 4\n"
                         "[[axis]]\nkey = \"fvm.riemann\"\nvalues = [\"hllc\", \"exact\"]\n"
                         "methods = [\"fvm\"]\n";
  const Study study = load_study(path.string());
  CHECK(study.error == StudyError::density_l1);  // sod-x has a Riemann reference
  const std::vector<StudyPoint> points = study_points(study);
  REQUIRE(points.size() == 2 * 2 + 1);
  CHECK(points[0].label == "fvm dx=0.02 fvm.riemann=\"hllc\"");
  CHECK(points[1].label == "fvm dx=0.02 fvm.riemann=\"exact\"");
  CHECK(points[3].label == "fvm dx=0.01 fvm.riemann=\"exact\"");
  CHECK(points[4].label == "sph dx=0.01");
  CHECK(points[4].settings.empty());

  const Scene fvm = point_scene(study, points[1]);
  CHECK(fvm.method == Method::fvm);
  CHECK(fvm.domain.cell_size == 0.02);
  CHECK(fvm.domain.y_min == 0.0);
  CHECK(fvm.domain.y_max == Approx(0.08));  // four rows
  CHECK(fvm.fvm.riemann == RiemannSolverKind::exact);
  const Scene sph = point_scene(study, points[4]);
  CHECK(sph.method == Method::sph);
  REQUIRE(sph.sph.particle_spacing);
  CHECK(*sph.sph.particle_spacing == 0.01);
  CHECK(sph.domain.y_max == Approx(0.04));
}
