// See fvm_simulation.hpp.
#include "run/fvm_simulation.hpp"

#include <algorithm>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "domain/regrid.hpp"
#include "domain/symmetry.hpp"
#include "fvm/health_check.hpp"
#include "fvm/initial_conditions.hpp"

namespace blast {
namespace {

std::string riemann_name(RiemannSolverKind kind) {
  return kind == RiemannSolverKind::exact ? "exact (Toro ch. 4)" : "HLLC (Toro ch. 10)";
}

}  // namespace

FvmSimulation::FvmSimulation(const Scene& scene)
    : boundaries_(simulated_domain(scene.domain).boundary),
      growth_params_(scene.growth),
      ambient_(IdealGas{scene.gamma}.to_conserved({scene.ambient.density, scene.ambient.velocity_x,
                                                   scene.ambient.velocity_y,
                                                   scene.ambient.pressure})) {
  const GridGeometry full = make_geometry(scene);
  const IdealGas gas{scene.gamma};
  if (!scene.growth.enabled) {
    solver_ = std::make_unique<CtuSolver>(full, boundaries_, gas, scene.fvm);
    set_initial_conditions(scene, solver_->geometry(), solver_->conserved());
    solver_->update_primitives();
    return;
  }
  // The initial state of the whole domain, cut to the first window: its cells are exactly
  // those of a fixed-domain run, and a region wider than the window is cut, not squeezed (the
  // growth below then enlarges the window until the region is inside with a margin).
  growth_.emplace(scene.growth, full, boundaries_, *scene.probes.center);
  ConservedFields everything;
  everything.resize(full.size());
  set_initial_conditions(scene, full, everything);
  boundaries_ = growth_->boundaries();
  solver_ = std::make_unique<CtuSolver>(growth_->geometry(), boundaries_, gas, scene.fvm);
  const CellWindow& w = growth_->window();
  const GridGeometry& g = solver_->geometry();
  ConservedFields& u = solver_->conserved();
  for (auto [from, to] : {std::pair{&everything.density, &u.density},
                          std::pair{&everything.momentum_x, &u.momentum_x},
                          std::pair{&everything.momentum_y, &u.momentum_y},
                          std::pair{&everything.energy, &u.energy}}) {
    for (int j = 0; j < g.ny; ++j) {
      std::copy_n(from->begin() + static_cast<std::ptrdiff_t>(full.index(w.i_begin, j + w.j_begin)),
                  g.nx, to->begin() + static_cast<std::ptrdiff_t>(g.index(0, j)));
    }
  }
  fill_ghost_cells(g, boundaries_, u);
  grow_while_near_edge();
  solver_->update_primitives();
}

double FvmSimulation::stable_time_step() {
  solver_->update_primitives();
  return solver_->cfl_time_step();
}

void FvmSimulation::advance(double dt) {
  solver_->advance(dt);
  fill_ghost_cells(solver_->geometry(), boundaries_, solver_->conserved());
  time_ += dt;
  ++steps_;
  if (growth_) grow_while_near_edge();
}

void FvmSimulation::grow_while_near_edge() {
  // Checked after every step: a disturbance moves at most about one cell per step (CFL < 1),
  // and the scheme's stencil spreads it by a few, so margin_cells >= ghost_cells + 4 keeps the
  // edge cells and the ghosts exactly ambient until the grid grows (see domain_growth.hpp).
  while (disturbance_near_edge(solver_->geometry(), solver_->conserved(), ambient_,
                               growth_params_.threshold, growth_params_.margin_cells,
                               growth_->growable_sides())) {
    const CellWindow old_window = growth_->window();
    const GridGeometry old_geometry = solver_->geometry();
    if (!growth_->grow()) break;
    const CellWindow& w = growth_->window();
    boundaries_ = growth_->boundaries();
    auto larger = std::make_unique<CtuSolver>(growth_->geometry(), boundaries_, solver_->gas(),
                                              solver_->params());
    carry_into_larger_grid(old_geometry, solver_->conserved(), larger->geometry(),
                           larger->conserved(), old_window.i_begin - w.i_begin,
                           old_window.j_begin - w.j_begin, ambient_);
    earlier_fallbacks_.traced_face_states += solver_->fallbacks().traced_face_states;
    earlier_fallbacks_.transverse_corrections += solver_->fallbacks().transverse_corrections;
    earlier_fallbacks_.first_order_steps += solver_->fallbacks().first_order_steps;
    solver_ = std::move(larger);
    fill_ghost_cells(solver_->geometry(), boundaries_, solver_->conserved());
    const GridGeometry& g = solver_->geometry();
    std::ostringstream event;
    event.precision(9);
    event << "step " << steps_ << ", t = " << time_ << ": domain grown to " << growth_->size()
          << " (" << g.nx * g.dx << " x " << g.ny * g.dy << " from (" << g.x_min << ", " << g.y_min
          << "), " << g.nx << " x " << g.ny << " cells): a disturbance came within "
          << growth_params_.margin_cells << " cells of an edge";
    events_.push_back(event.str());
  }
}

std::optional<std::string> FvmSimulation::health_problem() const {
  const auto bad = find_bad_cell(solver_->geometry(), solver_->conserved(), solver_->gas());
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

Totals FvmSimulation::totals() const {
  return grid_totals(solver_->geometry(), solver_->conserved());
}

std::optional<GridView> FvmSimulation::grid() const {
  return GridView{&solver_->geometry(), &solver_->conserved()};
}

std::vector<PlanItem> FvmSimulation::plan() const {
  const GridGeometry& g = solver_->geometry();
  const FvmParams& p = solver_->params();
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
  if (growth_) memory << " at the start (it grows with the domain)";
  items.push_back({"fvm memory", memory.str()});
  if (growth_) {
    std::ostringstream growth;
    growth << "from " << growth_params_.initial_size << " (" << g.nx << " x " << g.ny
           << " cells), by";
    for (std::size_t k = 0; k < growth_params_.increments.size(); ++k) {
      growth << (k ? ", then " : " ") << growth_params_.increments[k];
      if (k < growth_params_.limits.size()) growth << " up to " << growth_params_.limits[k];
    }
    growth << ", when a cell off the ambient gas by > " << growth_params_.threshold
           << " is within " << growth_params_.margin_cells << " cells of an edge";
    items.push_back({"fvm growing domain", growth.str()});
  }
  return items;
}

std::vector<std::pair<std::string, double>> FvmSimulation::counters() const {
  const auto& f = solver_->fallbacks();
  std::vector<std::pair<std::string, double>> list{
      {"fvm traced face states reset to cell values",
       static_cast<double>(f.traced_face_states + earlier_fallbacks_.traced_face_states)},
      {"fvm transverse corrections dropped",
       static_cast<double>(f.transverse_corrections + earlier_fallbacks_.transverse_corrections)},
      {"fvm steps redone first order (a cell went non-physical)",
       static_cast<double>(f.first_order_steps + earlier_fallbacks_.first_order_steps)}};
  if (growth_) list.emplace_back("fvm domain growths", static_cast<double>(events_.size()));
  return list;
}

void FvmSimulation::restore(const StateSnapshot& snapshot) {
  if (!snapshot.grid) throw std::runtime_error("the state has no grid to restore the FVM from");
  if (snapshot.particles) {
    throw std::runtime_error("the state has particles; the stand-alone FVM cannot restore them");
  }
  const StateSnapshot::Grid& s = *snapshot.grid;
  if (growth_ && growth_->adopt(s.nx, s.ny, s.x_min, s.y_min)) {
    // A growing run saved on one of its windows: continue on that window.
    boundaries_ = growth_->boundaries();
    solver_ = std::make_unique<CtuSolver>(growth_->geometry(), boundaries_, solver_->gas(),
                                          solver_->params());
  }
  time_ = snapshot.time;
  steps_ = snapshot.step;
  const GridGeometry& g = solver_->geometry();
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
  if (snapshot.gamma != solver_->gas().gamma) {
    throw std::runtime_error("the state's gamma " + std::to_string(snapshot.gamma) +
                             " is not the scene's " + std::to_string(solver_->gas().gamma));
  }
  copy_saved_grid(s, g, solver_->conserved());
  solver_->update_primitives();
}

void copy_saved_grid(const StateSnapshot::Grid& saved, const GridGeometry& g,
                     ConservedFields& u) {
  const std::size_t cells = static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny);
  const std::pair<const std::vector<double>*, CellField*> fields[] = {
      {&saved.density, &u.density},
      {&saved.momentum_x, &u.momentum_x},
      {&saved.momentum_y, &u.momentum_y},
      {&saved.energy, &u.energy}};
  for (const auto& [from, to] : fields) {
    if (from->size() != cells) throw std::runtime_error("the state's grid fields are incomplete");
    for (int j = 0; j < g.ny; ++j) {
      std::copy_n(from->data() + static_cast<std::size_t>(j) * g.nx, g.nx,
                  to->data() + g.index(0, j));
    }
  }
}

}  // namespace blast
