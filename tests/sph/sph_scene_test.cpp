// The [sph] scene section: spec defaults equal the SphParams defaults, the keys parse, and the
// shipped SPH scenes load and select the particle method.
#include <catch2/catch.hpp>
#include <string>

#include "scene/scene_parser.hpp"
#include "sph/lattice.hpp"

using namespace blast;

namespace {

const std::string k_scene = R"([scene]
name = "sph-minimal"
method = "sph"

[domain]
x = [0, 1]
y = [0.0, 0.5]
cell_size = 0.1

[ambient]
density = 1.0
pressure = 1.0

[time]
end = 0.1
)";

}  // namespace

TEST_CASE("[sph] defaults are the SphParams defaults", "[sph][scene]") {
  const Scene scene = parse_scene(k_scene, "a.toml");
  CHECK(scene.method == Method::sph);
  CHECK(scene.sph == SphParams{});
  CHECK(sph::particle_spacing(scene) == 0.1);
  CHECK(sph::frozen_layers(scene) == 9);  // 2 x 3h of the pilot Gaussian, h = 1.5 dx
}

TEST_CASE("[sph] keys parse and are validated", "[sph][scene]") {
  const Scene scene = parse_scene(k_scene + R"(
[sph]
particle_spacing = 0.05
kernel = "cubic-spline"
kernel_factor = 1.2
riemann = "hllc"
monotonicity = 1
interpolation = "delta"
g1 = 0.1
g2 = 0.0
cfl = 0.3
radial_velocity = -1.0
radial_center = [0.5, 0.25]
)",
                                  "a.toml");
  const SphParams& p = scene.sph;
  CHECK(*p.particle_spacing == 0.05);
  CHECK(p.kernel == SphKernel::cubic_spline);
  CHECK(p.kernel_factor == 1.2);
  CHECK(p.riemann == RiemannSolverKind::hllc);
  CHECK(p.monotonicity == SphMonotonicity::i02);
  CHECK(p.interpolation == SphInterpolation::delta);
  CHECK(p.conduction_g1 == 0.1);
  CHECK(p.conduction_g2 == 0.0);
  CHECK(p.cfl == 0.3);
  CHECK(p.radial_velocity == -1.0);
  CHECK((*p.radial_center == std::array<double, 2>{0.5, 0.25}));
  CHECK(sph::frozen_layers(scene) == 5);  // 2 x 2h of the spline, h = 1.2 dx

  CHECK_THROWS_WITH(parse_scene(k_scene + "[sph]\nmonotonicity = 3\n", "a.toml"),
                    Catch::Contains("[sph] monotonicity = 3"));
  CHECK_THROWS_WITH(parse_scene(k_scene + "[sph]\nkernel = \"wendland\"\n", "a.toml"),
                    Catch::Contains("[sph] kernel"));
  CHECK_THROWS_WITH(parse_scene(k_scene + "[sph]\nhfact = 1.5\n", "a.toml"),
                    Catch::Contains("unknown key 'hfact'"));
}

TEST_CASE("the shipped SPH scenes load", "[sph][scene]") {
  for (const char* name : {"sod-sph", "sedov-sph", "noh-sph", "blast-1kt-sph", "blast-10kt-sph"}) {
    INFO(name);
    const Scene scene = load_scene(std::string(BLAST_SOURCE_DIR) + "/scenes/" + name + ".toml");
    CHECK(scene.method == Method::sph);
  }
  const Scene one = load_scene(std::string(BLAST_SOURCE_DIR) + "/scenes/blast-1kt-sph.toml");
  CHECK(sph::particle_spacing(one) == 0.2);
  CHECK(one.sph.kernel_factor == 1.5);
  CHECK(one.sph.conduction_g1 == 0.25);
  CHECK(one.sph.conduction_g2 == 0.5);
  REQUIRE(one.regions.size() == 1);
  CHECK(one.regions[0].radius == 0.288);
  CHECK(one.regions[0].state.pressure == 2.11e13);
}
