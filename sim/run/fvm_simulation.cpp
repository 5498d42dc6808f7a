// See fvm_simulation.hpp.
#include "run/fvm_simulation.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "fvm/health_check.hpp"
#include "fvm/initial_conditions.hpp"

namespace blast {
namespace {

std::string riemann_name(RiemannSolverKind kind) {
  return kind == RiemannSolverKind::exact ? "exact (Toro ch. 4)" : "HLLC (Toro ch. 10)";
}

}  // namespace

FvmSimulation::FvmSimulation(const Scene& scene)
    : solver_(make_geometry(scene), scene.domain.boundary, IdealGas{scene.gamma}, scene.fvm),
      boundaries_(scene.domain.boundary) {
  set_initial_conditions(scene, solver_.geometry(), solver_.conserved());
  solver_.update_primitives();
}

double FvmSimulation::stable_time_step() {
  solver_.update_primitives();
  return solver_.cfl_time_step();
}

void FvmSimulation::advance(double dt) {
  solver_.advance(dt);
  fill_ghost_cells(solver_.geometry(), boundaries_, solver_.conserved());
}

std::optional<std::string> FvmSimulation::health_problem() const {
  const auto bad = find_bad_cell(solver_.geometry(), solver_.conserved(), solver_.gas());
  if (!bad) return std::nullopt;
  return bad->describe();
}

Totals grid_totals(const GridGeometry& g, const ConservedFields& f) {
  double mass = 0.0, momentum_x = 0.0, momentum_y = 0.0, energy = 0.0;
#pragma omp parallel for reduction(+ : mass, momentum_x, momentum_y, energy) schedule(static)
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t k = g.index(i, j);
      mass += f.density[k];
      momentum_x += f.momentum_x[k];
      momentum_y += f.momentum_y[k];
      energy += f.energy[k];
    }
  }
  const double area = g.cell_area();
  return {mass * area, momentum_x * area, momentum_y * area, energy * area};
}

Totals FvmSimulation::totals() const { return grid_totals(solver_.geometry(), solver_.conserved()); }

std::optional<GridView> FvmSimulation::grid() const {
  return GridView{&solver_.geometry(), &solver_.conserved()};
}

std::vector<PlanItem> FvmSimulation::plan() const {
  const GridGeometry& g = solver_.geometry();
  const FvmParams& p = solver_.params();
  std::vector<PlanItem> items;
  std::ostringstream grid;
  grid << g.nx << " x " << g.ny << " cells of " << g.dx << " x " << g.dy << ", " << g.ghost_cells
       << " ghost cells";
  items.push_back({"fvm grid", grid.str()});
  std::ostringstream scheme;
  scheme << "unsplit PLM/CTU (Colella 1990), "
         << (p.limiter == SlopeLimiter::mc ? "MC" : "fourth-order MC") << " limiter, "
         << riemann_name(p.riemann) << ", CFL " << p.cfl;
  items.push_back({"fvm scheme", scheme.str()});
  items.push_back({"fvm flattening", p.flattening ? "on (z0 " + std::to_string(p.flattening_z0) +
                                                        ", z1 " + std::to_string(p.flattening_z1) +
                                                        ", delta " +
                                                        std::to_string(p.flattening_delta) + ")"
                                                  : "off"});
  items.push_back({"fvm artificial viscosity",
                   p.artificial_viscosity > 0.0
                       ? "cvisc " + std::to_string(p.artificial_viscosity)
                       : "off"});
  std::ostringstream memory;
  memory << CtuSolver::memory_bytes(g, p) / (1024.0 * 1024.0) << " MiB";
  items.push_back({"fvm memory", memory.str()});
  return items;
}

std::vector<std::pair<std::string, double>> FvmSimulation::counters() const {
  const auto& f = solver_.fallbacks();
  return {{"fvm traced face states reset to cell values",
           static_cast<double>(f.traced_face_states)},
          {"fvm transverse corrections dropped", static_cast<double>(f.transverse_corrections)}};
}

void FvmSimulation::restore(const StateSnapshot& snapshot) {
  if (!snapshot.grid) throw std::runtime_error("the state has no grid to restore the FVM from");
  if (snapshot.particles) {
    throw std::runtime_error("the state has particles; the stand-alone FVM cannot restore them");
  }
  const StateSnapshot::Grid& s = *snapshot.grid;
  const GridGeometry& g = solver_.geometry();
  if (s.nx != g.nx || s.ny != g.ny || s.x_min != g.x_min || s.y_min != g.y_min || s.dx != g.dx ||
      s.dy != g.dy) {
    std::ostringstream why;
    why.precision(17);
    why << "the state's grid (" << s.nx << " x " << s.ny << " cells of " << s.dx << " x " << s.dy
        << " from (" << s.x_min << ", " << s.y_min << ")) is not the scene's (" << g.nx << " x "
        << g.ny << " cells of " << g.dx << " x " << g.dy << " from (" << g.x_min << ", "
        << g.y_min << "))";
    throw std::runtime_error(why.str());
  }
  if (snapshot.gamma != solver_.gas().gamma) {
    throw std::runtime_error("the state's gamma " + std::to_string(snapshot.gamma) +
                             " is not the scene's " + std::to_string(solver_.gas().gamma));
  }
  const std::size_t cells = static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny);
  ConservedFields& u = solver_.conserved();
  const std::pair<const std::vector<double>*, CellField*> fields[] = {
      {&s.density, &u.density},
      {&s.momentum_x, &u.momentum_x},
      {&s.momentum_y, &u.momentum_y},
      {&s.energy, &u.energy}};
  for (const auto& [from, to] : fields) {
    if (from->size() != cells) throw std::runtime_error("the state's grid fields are incomplete");
    for (int j = 0; j < g.ny; ++j) {
      std::copy_n(from->data() + static_cast<std::size_t>(j) * g.nx, g.nx,
                  to->data() + g.index(0, j));
    }
  }
  solver_.update_primitives();
}

}  // namespace blast
