// State files give back exactly what was written: every grid field bit for bit (compressed or
// not), the metadata, the primitives, particles; a saved state seen through SavedState is the
// live state again; writing is atomic.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>

#include "io/run_log.hpp"
#include "io/saved_state.hpp"
#include "io/state_directory.hpp"
#include "io/state_reader.hpp"
#include "io/state_writer.hpp"
#include "io_test_util.hpp"

using namespace blast;
using namespace blast::test;

namespace {

/// The FVM blast after a few steps (a state with structure in every field).
struct AdvancedBlast {
  Scene scene = blast_scene();
  FvmSimulation simulation{scene};
  AdvancedBlast() {
    for (int k = 0; k < 5; ++k) simulation.advance(0.2 * simulation.stable_time_step());
  }
  RunView view() const { return RunView{scene, simulation, 0.0125, 5, 1.5e-4, {}, 0.0, 2.5e-4}; }
};

StateSnapshot::Grid interior(const FvmSimulation& s) {
  const GridGeometry& g = s.solver().geometry();
  const ConservedFields& u = s.solver().conserved();
  StateSnapshot::Grid out;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t k = g.index(i, j);
      out.density.push_back(u.density[k]);
      out.momentum_x.push_back(u.momentum_x[k]);
      out.momentum_y.push_back(u.momentum_y[k]);
      out.energy.push_back(u.energy[k]);
    }
  }
  return out;
}

/// Particles with awkward values: signed zeros, subnormals, huge and tiny, NaN, big ids.
struct Particles {
  std::vector<std::int64_t> id;
  std::vector<double> x, y, vx, vy, rho, p, e, m, h;
  std::vector<std::int8_t> region;
  explicit Particles(std::size_t n) {
    std::mt19937_64 random(42);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t k = 0; k < n; ++k) {
      id.push_back(static_cast<std::int64_t>(k * 7919) + (std::int64_t{1} << 40));
      for (auto* v : {&x, &y, &vx, &vy, &rho, &p, &e, &m, &h}) v->push_back(u(random));
      region.push_back(static_cast<std::int8_t>(1 + k % 3));
    }
    if (n < 3) return;
    x[0] = -0.0;
    y[0] = std::numeric_limits<double>::denorm_min();
    vx[1] = 1e300;
    vy[1] = -1e-300;
    rho[2] = std::numeric_limits<double>::quiet_NaN();
  }
  ParticleView view() const {
    return {id.size(),  id.data(), x.data(), y.data(), vx.data(), vy.data(),
            rho.data(), p.data(),  e.data(), m.data(), h.data(),  region.data()};
  }
};

}  // namespace

TEST_CASE("a state file gives back every grid field and the metadata exactly", "[io]") {
  const fs::path dir = fresh_directory("roundtrip");
  const AdvancedBlast blast;
  for (int level : {0, 1, 6}) {
    const fs::path path = dir / ("state_" + std::to_string(level) + ".h5");
    write_state_file(path, state_record(blast.view()), {level, false, true});
    const LoadedState s = read_state_file(path);
    INFO("gzip level " << level);
    CHECK(s.metadata.format_version == k_state_format_version);
    CHECK(s.metadata.scene_text == blast.scene.source_text);
    CHECK(s.metadata.scene_name == "io-blast");
    CHECK(s.metadata.method == "fvm");
    CHECK(s.metadata.code_version == code_version());
    CHECK(s.snapshot.time == 0.0125);
    CHECK(s.snapshot.step == 5);
    CHECK(s.snapshot.dt == 1.5e-4);
    CHECK(s.snapshot.growth_reference_dt == 2.5e-4);
    CHECK(s.snapshot.gamma == 1.4);
    REQUIRE(s.snapshot.grid);
    const auto& g = *s.snapshot.grid;
    CHECK(g.nx == 40);
    CHECK(g.ny == 40);
    CHECK(g.x_min == 0.0);
    CHECK(g.dx == 0.025);
    const StateSnapshot::Grid live = interior(blast.simulation);
    CHECK(same_bits(g.density, live.density));
    CHECK(same_bits(g.momentum_x, live.momentum_x));
    CHECK(same_bits(g.momentum_y, live.momentum_y));
    CHECK(same_bits(g.energy, live.energy));
    // Without SPH every cell is FVM only.
    CHECK(g.region == std::vector<std::int8_t>(1600, 0));
    CHECK(s.extra_grid_fields.empty());
    CHECK_FALSE(s.snapshot.particles);
  }
  CHECK(fs::file_size(dir / "state_1.h5") < fs::file_size(dir / "state_0.h5"));
}

TEST_CASE("primitives are written when asked, as the EOS gives them", "[io]") {
  const fs::path dir = fresh_directory("primitives");
  const AdvancedBlast blast;
  write_state_file(dir / "s.h5", state_record(blast.view()), {0, true, true});
  const LoadedState s = read_state_file(dir / "s.h5");
  REQUIRE(s.extra_grid_fields.size() == 3);
  const StateSnapshot::Grid live = interior(blast.simulation);
  const IdealGas gas{1.4};
  for (const NamedGridField& f : s.extra_grid_fields) {
    INFO(f.name);
    REQUIRE(f.values.size() == 1600);
    for (std::size_t k = 0; k < 1600; ++k) {
      const Primitive q = gas.to_primitive(
          {live.density[k], live.momentum_x[k], live.momentum_y[k], live.energy[k]});
      const double expected = f.name == "pressure"     ? q.pressure
                              : f.name == "velocity_x" ? q.velocity_x
                                                       : q.velocity_y;
      REQUIRE(f.values[k] == expected);
    }
  }
}

TEST_CASE("particles round-trip exactly, awkward values included", "[io]") {
  const fs::path dir = fresh_directory("particles");
  const Particles particles(1000);
  StateRecord record;
  record.metadata.scene_name = "particles";
  record.time = 1.0;
  record.step = 3;
  record.particles = particles.view();
  for (int level : {0, 3}) {
    write_state_file(dir / "p.h5", record, {level, false, true});
    const LoadedState s = read_state_file(dir / "p.h5");
    CHECK_FALSE(s.snapshot.grid);
    REQUIRE(s.snapshot.particles);
    const auto& p = *s.snapshot.particles;
    CHECK(p.id == particles.id);
    CHECK(same_bits(p.position_x, particles.x));
    CHECK(same_bits(p.position_y, particles.y));
    CHECK(same_bits(p.velocity_x, particles.vx));
    CHECK(same_bits(p.velocity_y, particles.vy));
    CHECK(same_bits(p.density, particles.rho));
    CHECK(same_bits(p.pressure, particles.p));
    CHECK(same_bits(p.internal_energy, particles.e));
    CHECK(same_bits(p.mass, particles.m));
    CHECK(same_bits(p.smoothing_length, particles.h));
    CHECK(p.region == particles.region);
  }
  // No particles at all is still a state with a /particles group.
  const Particles none(0);
  record.particles = none.view();
  write_state_file(dir / "none.h5", record);
  const LoadedState s = read_state_file(dir / "none.h5");
  REQUIRE(s.snapshot.particles);
  CHECK(s.snapshot.particles->id.empty());
}

TEST_CASE("a saved state seen through SavedState is the live state again", "[io]") {
  const fs::path dir = fresh_directory("saved-state");
  const AdvancedBlast blast;
  write_state_file(dir / "a.h5", state_record(blast.view()));
  SavedState saved(read_state_file(dir / "a.h5"), blast.scene.domain, blast.scene.fvm.ghost_cells);
  CHECK(saved.method_name() == "fvm");
  CHECK(saved.time() == 0.0125);
  CHECK(saved.step() == 5);
  const Totals a = saved.totals(), b = blast.simulation.totals();
  CHECK(a.mass == b.mass);
  CHECK(a.momentum_x == b.momentum_x);
  CHECK(a.energy == b.energy);
  REQUIRE(saved.grid());
  CHECK(saved.grid()->region == nullptr);  // all cells FVM only, as the live view had it
  CHECK_THROWS_AS(saved.advance(1.0), std::logic_error);

  // Writing the saved state again gives the same state.
  RunView view{blast.scene, saved, saved.time(), saved.step(), 1.5e-4, {}, 0.0, 2.5e-4};
  write_state_file(dir / "b.h5", state_record(view));
  require_identical(read_state_file(dir / "a.h5").snapshot, read_state_file(dir / "b.h5").snapshot);
}

TEST_CASE("writing leaves no temporary file, and a failed write names the file", "[io]") {
  const fs::path dir = fresh_directory("atomic");
  const AdvancedBlast blast;
  write_state_file(dir / state_file_name(5), state_record(blast.view()));
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  CHECK(names == std::vector<std::string>{"state_000005.h5"});
  const fs::path missing = dir / "no-such-folder" / "state_000005.h5";
  CHECK_THROWS_WITH(write_state_file(missing, state_record(blast.view())),
                    Catch::StartsWith(missing.string() + ": cannot create the file"));
}

TEST_CASE("state file names carry the step and sort by it", "[io]") {
  CHECK(state_file_name(0) == "state_000000.h5");
  CHECK(state_file_name(123) == "state_000123.h5");
  CHECK(state_file_name(12345678) == "state_12345678.h5");
  CHECK(state_file_step("state_000123.h5") == 123);
  CHECK(state_file_step("state_12345678.h5") == 12345678);
  CHECK_FALSE(state_file_step("state_000123.h5.tmp.42"));
  CHECK_FALSE(state_file_step("state_.h5"));
  CHECK_FALSE(state_file_step("states.xdmf"));
  CHECK_FALSE(state_file_step("state_12a.h5"));
}
