// See saved_state.hpp.
#include "io/saved_state.hpp"

#include <algorithm>
#include <stdexcept>

#include "domain/symmetry.hpp"
#include "fvm/boundary.hpp"
#include "run/fvm_simulation.hpp"

namespace blast {

SavedState::SavedState(LoadedState state, const Domain& domain, int ghost_cells)
    : state_(std::move(state)), gas_{state_.snapshot.gamma} {
  if (!state_.snapshot.grid) return;
  const StateSnapshot::Grid& s = *state_.snapshot.grid;
  geometry_.nx = s.nx;
  geometry_.ny = s.ny;
  // Ghost cells are filled from as many interior cells; a grid thinner than that gets fewer.
  geometry_.ghost_cells = std::max(0, std::min({ghost_cells, s.nx, s.ny}));
  geometry_.x_min = s.x_min;
  geometry_.y_min = s.y_min;
  geometry_.dx = s.dx;
  geometry_.dy = s.dy;
  conserved_.resize(geometry_.size());
  const std::pair<const std::vector<double>*, CellField*> fields[] = {
      {&s.density, &conserved_.density},
      {&s.momentum_x, &conserved_.momentum_x},
      {&s.momentum_y, &conserved_.momentum_y},
      {&s.energy, &conserved_.energy}};
  for (const auto& [from, to] : fields) {
    for (int j = 0; j < s.ny; ++j) {
      std::copy_n(from->data() + static_cast<std::size_t>(j) * s.nx, s.nx,
                  to->data() + geometry_.index(0, j));
    }
  }
  // The simulated domain's boundaries (a quadrant's inner sides are mirror walls); a side of a
  // growing domain's window that had not reached the domain's edge was open (outflow).
  const Domain simulated = simulated_domain(domain);
  BoundarySet sides = simulated.boundary;
  const double tolerance = 1e-6 * std::min(s.dx, s.dy);
  if (s.x_min > simulated.x_min + tolerance) sides[0] = BoundaryKind::outflow;
  if (s.x_min + s.nx * s.dx < simulated.x_max - tolerance) sides[1] = BoundaryKind::outflow;
  if (s.y_min > simulated.y_min + tolerance) sides[2] = BoundaryKind::outflow;
  if (s.y_min + s.ny * s.dy < simulated.y_max - tolerance) sides[3] = BoundaryKind::outflow;
  if (geometry_.ghost_cells > 0) fill_ghost_cells(geometry_, sides, conserved_);
}

std::string SavedState::method_name() const {
  return state_.metadata.method.empty() ? "saved state" : state_.metadata.method;
}

double SavedState::stable_time_step() {
  throw std::logic_error("a saved state cannot step");
}

void SavedState::advance(double) {
  throw std::logic_error("a saved state cannot step");
}

Totals SavedState::totals() const {
  Totals t;
  if (state_.snapshot.grid) t = grid_totals(geometry_, conserved_);
  if (const auto& p = state_.snapshot.particles) {
    for (std::size_t k = 0; k < p->id.size(); ++k) {
      const double m = p->mass[k], u = p->velocity_x[k], v = p->velocity_y[k];
      t.mass += m;
      t.momentum_x += m * u;
      t.momentum_y += m * v;
      t.energy += m * (p->internal_energy[k] + 0.5 * (u * u + v * v));
    }
  }
  return t;
}

std::optional<GridView> SavedState::grid() const {
  if (!state_.snapshot.grid) return std::nullopt;
  // A method without SPH regions writes all cells as FVM only; it showed no region array live.
  const auto& region = state_.snapshot.grid->region;
  const bool flagged = std::any_of(region.begin(), region.end(), [](std::int8_t r) {
    return r != static_cast<std::int8_t>(CellRegion::fvm_only);
  });
  return GridView{&geometry_, &conserved_, flagged ? &region : nullptr};
}

std::optional<ParticleView> SavedState::particles() const {
  const auto& p = state_.snapshot.particles;
  if (!p) return std::nullopt;
  return ParticleView{p->id.size(),
                      p->id.data(),
                      p->position_x.data(),
                      p->position_y.data(),
                      p->velocity_x.data(),
                      p->velocity_y.data(),
                      p->density.data(),
                      p->pressure.data(),
                      p->internal_energy.data(),
                      p->mass.data(),
                      p->smoothing_length.data(),
                      p->region.data()};
}

}  // namespace blast
