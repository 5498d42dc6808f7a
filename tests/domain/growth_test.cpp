// The growing domain (paper sec. 5.1, [domain_growth]): the schedule of side lengths, the
// windows of whole cells, the regrid that keeps the old cells bit for bit, and a growing Sedov
// run against a fixed run on the largest domain.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <optional>

#include "domain/domain_growth.hpp"
#include "domain/regrid.hpp"
#include "fvm/initial_conditions.hpp"
#include "run/fvm_simulation.hpp"
#include "run/run_loop.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_parser.hpp"

using namespace blast;

namespace {

GridGeometry paper_grid() {
  // The paper's 100 m x 100 m at 20 cm: 500 x 500 cells from (-50, -50).
  GridGeometry g;
  g.nx = g.ny = 500;
  g.ghost_cells = 4;
  g.x_min = g.y_min = -50.0;
  g.dx = g.dy = 0.2;
  return g;
}

const BoundarySet k_open{BoundaryKind::outflow, BoundaryKind::outflow, BoundaryKind::outflow,
                         BoundaryKind::outflow};

/// Sedov (E = 1 per unit length, rho = 1, p = 1e-5) centred in [0, 1]^2 at 1/128.
Scene sedov(bool growing) {
  Scene s;
  s.name = "sedov-growth";
  s.domain.cell_size = 1.0 / 128;
  s.ambient = {1.0, 0.0, 0.0, 1e-5};
  Region charge;
  charge.shape = RegionShape::circle;
  charge.center = {0.5, 0.5};
  charge.radius = 0.03;
  charge.state = {1.0, 0.0, 0.0, 1.0};
  charge.energy = 1.0;
  charge.subsamples = 16;
  s.regions.push_back(charge);
  s.probes.center = std::array<double, 2>{0.5, 0.5};
  s.time.end_time = 0.08;  // the shock at r ~ t^(1/2) = 0.28: the window grows several times
  s.growth.enabled = growing;
  s.growth.initial_size = 0.25;
  s.growth.increments = {0.0625, 0.125};
  s.growth.limits = {0.5};
  return s;
}

}  // namespace

TEST_CASE("growth schedule: +5 m to 50 m, +10 m to 100 m, +25 m after (paper sec. 5.1)",
          "[domain]") {
  const DomainGrowthParams p;  // the defaults are the paper's
  CHECK(p.initial_size == 10.0);
  double size = p.initial_size;
  std::vector<double> sizes;
  while (size < 200.0) sizes.push_back(size = next_domain_size(p, size));
  CHECK(sizes == std::vector<double>{15, 20, 25, 30, 35, 40, 45, 50, 60, 70, 80, 90, 100, 125,
                                     150, 175, 200});
}

TEST_CASE("growth windows are whole cells around the blast, clipped to the domain", "[domain]") {
  DomainGrowth growth(DomainGrowthParams{}, paper_grid(), k_open, {0.0, 0.0});
  // 10 m around the origin: faces at -5 and 5 m, cells 225 to 275.
  CHECK(growth.window() == CellWindow{225, 275, 225, 275});
  const GridGeometry g = growth.geometry();
  CHECK(g.nx == 50);
  CHECK(g.x_min == Approx(-5.0).margin(1e-12));
  CHECK(growth.boundaries() == k_open);
  // 15 m: +-7.5 m is half a cell off the faces, so the window is rounded out to 15.2 m.
  REQUIRE(growth.grow());
  CHECK(growth.size() == 15.0);
  CHECK(growth.window() == CellWindow{212, 288, 212, 288});
  // The last windows are clipped to the 100 m domain, and then growth stops.
  while (growth.grow()) {
  }
  CHECK(growth.window() == CellWindow{0, 500, 0, 500});
  CHECK(growth.growable_sides() == std::array<bool, 4>{false, false, false, false});
  // A quadrant (inner sides mirror walls) grows on its outer sides only.
  GridGeometry quadrant = paper_grid();
  quadrant.nx = quadrant.ny = 250;
  quadrant.x_min = quadrant.y_min = 0.0;
  const BoundarySet mirrored{BoundaryKind::reflect, BoundaryKind::outflow, BoundaryKind::reflect,
                             BoundaryKind::outflow};
  DomainGrowth quarter(DomainGrowthParams{}, quadrant, mirrored, {0.0, 0.0});
  CHECK(quarter.window() == CellWindow{0, 25, 0, 25});
  CHECK(quarter.growable_sides() == std::array<bool, 4>{false, true, false, true});
  CHECK(quarter.boundaries() == mirrored);
}

TEST_CASE("regrid keeps the old cells bit for bit and adds ambient gas", "[domain]") {
  GridGeometry small;
  small.nx = 6;
  small.ny = 5;
  small.dx = small.dy = 0.5;
  GridGeometry large = small;
  large.nx = 10;
  large.ny = 9;
  large.x_min = small.x_min - 2 * small.dx;
  large.y_min = small.y_min - 1 * small.dy;
  ConservedFields old;
  old.resize(small.size());
  for (int j = 0; j < small.ny; ++j) {
    for (int i = 0; i < small.nx; ++i) {
      const std::size_t k = small.index(i, j);
      old.density[k] = 1.0 + std::sin(0.7 * i + 1.3 * j) / 3.0;
      old.momentum_x[k] = std::cos(1.1 * i - 0.4 * j);
      old.momentum_y[k] = std::sin(0.3 * i * j);
      old.energy[k] = 5.0 + std::cos(0.9 * i + 0.2 * j);
    }
  }
  const Conserved ambient{1.225, 0.0, 0.0, 255000.0};
  ConservedFields grown;
  carry_into_larger_grid(small, old, large, grown, 2, 1, ambient);
  for (int j = 0; j < large.ny; ++j) {
    for (int i = 0; i < large.nx; ++i) {
      const std::size_t k = large.index(i, j);
      const bool old_cell = i >= 2 && i < 8 && j >= 1 && j < 6;
      if (old_cell) {
        const std::size_t o = small.index(i - 2, j - 1);
        REQUIRE(grown.density[k] == old.density[o]);
        REQUIRE(grown.momentum_x[k] == old.momentum_x[o]);
        REQUIRE(grown.momentum_y[k] == old.momentum_y[o]);
        REQUIRE(grown.energy[k] == old.energy[o]);
      } else {
        REQUIRE(grown.density[k] == ambient.density);
        REQUIRE(grown.momentum_x[k] == 0.0);
        REQUIRE(grown.energy[k] == ambient.energy);
      }
    }
  }
  // Totals: the old ones plus the ambient gas of the 10 x 9 - 6 x 5 = 60 new cells.
  const Totals before = grid_totals(small, old), after = grid_totals(large, grown);
  const double added_area = 60 * small.cell_area();
  CHECK(after.mass == Approx(before.mass + ambient.density * added_area).epsilon(1e-15));
  CHECK(after.energy == Approx(before.energy + ambient.energy * added_area).epsilon(1e-15));
  CHECK(after.momentum_x == Approx(before.momentum_x).epsilon(1e-15));
  CHECK_THROWS(carry_into_larger_grid(large, grown, small, old, 0, 0, ambient));
}

TEST_CASE("a growing Sedov run is the fixed large-domain run, bit for bit", "[domain][fvm]") {
  // With threshold 0 (any change counts) and a margin of ghost_cells + 6 cells, the cells at
  // and beyond the window's edges are exactly ambient until the window grows, as they are on
  // the large grid: the CTU update of uniform cells is exact, so both runs compute the same
  // numbers in the same order, and the CFL step is set by the blast, not the ambient cells.
  Scene growing = sedov(true);
  growing.growth.threshold = 0.0;
  growing.growth.margin_cells = 10;
  const Scene fixed = sedov(false);
  FvmSimulation a(growing), b(fixed);
  CHECK(a.solver().geometry().nx == 32);  // 0.25 at 1/128
  const RunSummary ra = run_simulation(growing, a, {});
  const RunSummary rb = run_simulation(fixed, b, {});
  REQUIRE(ra.outcome.completed);
  REQUIRE(rb.outcome.completed);
  CHECK(ra.steps == rb.steps);
  INFO("events:\n" << [&] {
    std::string t;
    for (const auto& e : a.events()) t += e + "\n";
    return t;
  }());
  CHECK(a.events().size() >= 3);
  const GridGeometry& g = a.solver().geometry();
  const GridGeometry& f = b.solver().geometry();
  REQUIRE(g.nx < f.nx);  // it has not grown to the whole domain: the comparison below is fair
  const CellWindow& w = a.growth()->window();
  const ConservedFields& u = a.solver().conserved();
  const ConservedFields& v = b.solver().conserved();
  const double ambient_energy = IdealGas{1.4}.to_conserved({1.0, 0.0, 0.0, 1e-5}).energy;
  long differing = 0;
  for (int j = 0; j < f.ny; ++j) {
    for (int i = 0; i < f.nx; ++i) {
      const std::size_t k = f.index(i, j);
      const bool inside = i >= w.i_begin && i < w.i_end && j >= w.j_begin && j < w.j_end;
      if (inside) {
        const std::size_t m = g.index(i - w.i_begin, j - w.j_begin);
        differing += u.density[m] != v.density[k] || u.momentum_x[m] != v.momentum_x[k] ||
                     u.momentum_y[m] != v.momentum_y[k] || u.energy[m] != v.energy[k];
      } else {
        // Outside the window the large run is still the ambient gas, bit for bit.
        differing += v.density[k] != 1.0 || v.momentum_x[k] != 0.0 || v.momentum_y[k] != 0.0 ||
                     v.energy[k] != ambient_energy;
      }
    }
  }
  CHECK(differing == 0);
  // Mass: the fixed run's, i.e. the growing run's plus the ambient gas outside its window.
  const double outside_area = (f.nx * f.ny - g.nx * g.ny) * g.cell_area();
  CHECK(a.totals().mass + outside_area == Approx(b.totals().mass).epsilon(1e-14));
}

namespace {

/// max |rho_growing - rho_fixed| over the growing run's final window, and the peak density.
std::pair<double, double> density_difference(const Scene& growing) {
  const Scene fixed = sedov(false);
  FvmSimulation a(growing), b(fixed);
  REQUIRE(run_simulation(growing, a, {}).outcome.completed);
  REQUIRE(run_simulation(fixed, b, {}).outcome.completed);
  const GridGeometry& g = a.solver().geometry();
  const GridGeometry& f = b.solver().geometry();
  const CellWindow& w = a.growth()->window();
  double worst = 0.0, peak = 0.0;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const double rho_fixed = b.solver().conserved().density[f.index(i + w.i_begin, j + w.j_begin)];
      peak = std::max(peak, rho_fixed);
      worst = std::max(worst, std::abs(a.solver().conserved().density[g.index(i, j)] - rho_fixed));
    }
  }
  return {worst, peak};
}

}  // namespace

TEST_CASE("the default threshold and margin are exact too, a coarse one is close, not exact",
          "[domain][fvm]") {
  // Defaults (1e-6, 10 cells): the front of a shock is steep, so the window grows before any
  // change, however small, reaches its edge.
  const auto [exact, peak] = density_difference(sedov(true));
  CHECK(peak > 3.0);
  CHECK(exact == 0.0);
  // A 5 % threshold and a 2-cell margin let the shock's foot reach the outflow edge before the
  // window grows: the zero-gradient ghosts there are not the large grid's cells, and the
  // difference is carried inward. It stays small next to the peak density.
  Scene coarse = sedov(true);
  coarse.growth.threshold = 0.05;
  coarse.growth.margin_cells = 2;
  const auto [worst, coarse_peak] = density_difference(coarse);
  INFO("largest density difference " << worst << " (peak density " << coarse_peak << ")");
  CHECK(worst > 0.0);
  CHECK(worst < 0.05 * coarse_peak);
}

TEST_CASE("[domain_growth] errors name the file, line and key", "[domain][scene]") {
  const std::string head =
      "[scene]\nname = \"g\"\nmethod = \"hybrid\"\n[domain]\nx = [-5.0, 5.0]\ny = [-5.0, 5.0]\n"
      "cell_size = 0.5\n[ambient]\ndensity = 1.0\npressure = 1.0\n[time]\nend = 1.0\n";
  auto error_of = [&](const std::string& tail) {
    try {
      parse_scene(head + tail, "g.toml");
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error_of("[domain_growth]\nenabled = true\ninitial_size = 2.0\n"),
             Catch::Contains("g.toml:14: [domain_growth] enabled = true is for method \"fvm\" or "
                             "\"sph\""));
  CHECK_THAT(error_of("[domain_growth]\ninitial_size = 10.0\nenabled = true\n"),
             Catch::Contains("g.toml:14: [domain_growth] initial_size = 10 must be smaller than "
                             "the [domain]"));
  CHECK_THAT(error_of("[domain_growth]\nincrements = [1.0]\n"),
             Catch::Contains("g.toml:14: [domain_growth] increments has 1 values; it needs one "
                             "more than limits (2)"));
  CHECK_THAT(error_of("[domain_growth]\nlimits = [3.0, 2.0]\n"),
             Catch::Contains("g.toml:14: [domain_growth] limits[1] = 2 must be > limits[0] = 3"));
  CHECK_THAT(error_of("[domain_growth]\nmargin_cells = 0\n"),
             Catch::Contains("g.toml:14: [domain_growth] margin_cells = 0 must be >= 1"));
}

namespace {

/// The growth reference of the last step, as a restart state saves it.
class LastView final : public Observer {
 public:
  explicit LastView(std::optional<double>& reference) : reference_(reference) {}
  std::string name() const override { return "last"; }
  void on_finish(const RunView& v, const RunOutcome&) override {
    reference_ = v.growth_reference_dt;
  }

 private:
  std::optional<double>& reference_;
};

StateSnapshot snapshot_of(const FvmSimulation& simulation, double time, long step,
                          std::optional<double> reference) {
  StateSnapshot s;
  s.time = time;
  s.step = step;
  s.growth_reference_dt = reference;
  s.gamma = simulation.gas().gamma;
  const GridGeometry& g = simulation.solver().geometry();
  const ConservedFields& u = simulation.solver().conserved();
  StateSnapshot::Grid grid;
  grid.nx = g.nx;
  grid.ny = g.ny;
  grid.x_min = g.x_min;
  grid.y_min = g.y_min;
  grid.dx = g.dx;
  grid.dy = g.dy;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t k = g.index(i, j);
      grid.density.push_back(u.density[k]);
      grid.momentum_x.push_back(u.momentum_x[k]);
      grid.momentum_y.push_back(u.momentum_y[k]);
      grid.energy.push_back(u.energy[k]);
    }
  }
  s.grid = std::move(grid);
  return s;
}

}  // namespace

TEST_CASE("a growing run restarts on its saved window and ends as the uninterrupted run",
          "[domain][fvm]") {
  const Scene scene = sedov(true);
  Scene first_part = scene;
  first_part.time.max_steps = 30;  // after two growths, before the others
  FvmSimulation first(first_part);
  std::optional<double> reference;
  std::vector<std::unique_ptr<Observer>> observers;
  observers.push_back(std::make_unique<LastView>(reference));
  const RunSummary part = run_simulation(first_part, first, observers);
  REQUIRE(part.steps == 30);
  REQUIRE(first.events().size() >= 2);

  FvmSimulation resumed(scene);  // starts on the first window ...
  resumed.restore(snapshot_of(first, part.time, part.steps, reference));
  // ... and continues on the saved one.
  CHECK(resumed.solver().geometry().nx == first.solver().geometry().nx);
  CHECK(resumed.growth()->window() == first.growth()->window());
  REQUIRE(run_simulation(scene, resumed, {}, RunStart{part.time, part.steps, reference})
              .outcome.completed);
  FvmSimulation uninterrupted(scene);
  REQUIRE(run_simulation(scene, uninterrupted, {}).outcome.completed);
  REQUIRE(resumed.growth()->window() == uninterrupted.growth()->window());
  CHECK(resumed.solver().conserved().density == uninterrupted.solver().conserved().density);
  CHECK(resumed.solver().conserved().energy == uninterrupted.solver().conserved().energy);
}
