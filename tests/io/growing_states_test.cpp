// States of a growing domain ([domain_growth], paper sec. 5.1): each state file holds the grid
// of its own moment, states.xdmf describes each state by its own grid, and a saved state reads
// back as the simulation's grid at that time (what replay and restart rely on).
#include <catch2/catch.hpp>

#include <fstream>
#include <set>
#include <sstream>

#include "io/saved_state.hpp"
#include "io/state_directory.hpp"
#include "io/state_reader.hpp"
#include "io_test_util.hpp"

using namespace blast;

TEST_CASE("a growing domain's states each keep their own grid", "[io][domain]") {
  const std::filesystem::path dir = test::fresh_directory("growing-states");
  const Scene scene = parse_scene(R"([scene]
name = "io-growing"

[domain]
x = [0.0, 1.0]
y = [0.0, 1.0]
cell_size = 0.0125

[domain_growth]
enabled = true
initial_size = 0.3
increments = [0.1]
limits = []
margin_cells = 8

[ambient]
density = 1.0
pressure = 1e-3

[[region]]
shape = "circle"
center = [0.5, 0.5]
radius = 0.04
density = 1.0
energy = 0.2

[time]
end = 0.03

[output]
times = [0.005, 0.01, 0.02]
progress = false

[probes]
enabled = false

[states]
enabled = true
)", "io-growing.toml");
  FvmSimulation simulation(scene);
  std::vector<std::unique_ptr<Observer>> observers;
  observers.push_back(std::make_unique<StateObserver>(dir / "states", scene, std::nullopt));
  REQUIRE(run_simulation(scene, simulation, observers).outcome.completed);
  REQUIRE_FALSE(simulation.events().empty());

  std::set<int> sizes;
  std::string dimensions;
  for (const StateFileEntry& f : list_state_files(dir / "states")) {
    const StateHeader header = read_state_header(f.path);
    REQUIRE(header.grid);
    sizes.insert(header.grid->nx);
    dimensions += "Dimensions=\"2 " + std::to_string(header.grid->ny + 1) + " " +
                  std::to_string(header.grid->nx + 1) + "\"\n";
  }
  INFO("grid widths of the states: " << sizes.size());
  CHECK(sizes.size() >= 2);  // the grid grew between outputs
  std::ifstream xdmf(dir / "states" / "states.xdmf");
  std::stringstream text;
  text << xdmf.rdbuf();
  std::istringstream wanted(dimensions);
  for (std::string line; std::getline(wanted, line);) CHECK_THAT(text.str(), Catch::Contains(line));

  // The last state is the simulation's final grid, cell for cell.
  const auto newest = list_state_files(dir / "states").back();
  const SavedState saved(read_state_file(newest.path), scene.domain, scene.fvm.ghost_cells);
  const GridGeometry& g = simulation.solver().geometry();
  REQUIRE(saved.grid()->geometry->nx == g.nx);
  CHECK(saved.grid()->geometry->x_min == g.x_min);
  CHECK(saved.totals().mass == simulation.totals().mass);
  CHECK(saved.totals().energy == simulation.totals().energy);
}
