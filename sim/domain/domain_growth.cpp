// See domain_growth.hpp.
#include "domain/domain_growth.hpp"

#include <algorithm>
#include <cmath>

namespace blast {

double next_domain_size(const DomainGrowthParams& params, double size) {
  for (std::size_t k = 0; k < params.limits.size(); ++k) {
    if (size < params.limits[k]) return size + params.increments[k];
  }
  return size + params.increments.back();
}

DomainGrowth::DomainGrowth(const DomainGrowthParams& params, const GridGeometry& full,
                           const BoundarySet& full_boundaries, std::array<double, 2> center)
    : params_(params),
      full_(full),
      full_boundaries_(full_boundaries),
      center_(center),
      size_(params.initial_size),
      window_(window_for(params.initial_size)) {}

CellWindow DomainGrowth::window_for(double size) const {
  // Cell faces are at x_min + k dx; round the square [c - size/2, c + size/2] out to faces (a
  // relative 1e-9 of a cell absorbs the rounding of faces that the square meets exactly).
  auto low = [&](double centre, double origin, double h, int cells) {
    return std::clamp(static_cast<int>(std::floor((centre - 0.5 * size - origin) / h + 1e-9)), 0,
                      cells);
  };
  auto high = [&](double centre, double origin, double h, int cells) {
    return std::clamp(static_cast<int>(std::ceil((centre + 0.5 * size - origin) / h - 1e-9)), 0,
                      cells);
  };
  CellWindow w{low(center_[0], full_.x_min, full_.dx, full_.nx),
               high(center_[0], full_.x_min, full_.dx, full_.nx),
               low(center_[1], full_.y_min, full_.dy, full_.ny),
               high(center_[1], full_.y_min, full_.dy, full_.ny)};
  // The solver needs at least ghost_cells interior cells per axis (they fill the ghosts).
  const int fewest = full_.ghost_cells;
  while (w.nx() < fewest) {
    if (w.i_begin > 0) --w.i_begin;
    if (w.nx() < fewest && w.i_end < full_.nx) ++w.i_end;
  }
  while (w.ny() < fewest) {
    if (w.j_begin > 0) --w.j_begin;
    if (w.ny() < fewest && w.j_end < full_.ny) ++w.j_end;
  }
  return w;
}

GridGeometry DomainGrowth::geometry() const {
  GridGeometry g = full_;
  g.nx = window_.nx();
  g.ny = window_.ny();
  g.x_min = full_.x_min + window_.i_begin * full_.dx;
  g.y_min = full_.y_min + window_.j_begin * full_.dy;
  if (window_.i_begin == 0) g.x_min = full_.x_min;
  if (window_.j_begin == 0) g.y_min = full_.y_min;
  return g;
}

std::array<bool, 4> DomainGrowth::growable_sides() const {
  return {window_.i_begin > 0, window_.i_end < full_.nx, window_.j_begin > 0,
          window_.j_end < full_.ny};
}

BoundarySet DomainGrowth::boundaries() const {
  const std::array<bool, 4> inside = growable_sides();
  BoundarySet b = full_boundaries_;
  for (int s = 0; s < 4; ++s) {
    if (inside[s]) b[s] = BoundaryKind::outflow;
  }
  return b;
}

bool DomainGrowth::grow() {
  const CellWindow everything{0, full_.nx, 0, full_.ny};
  if (window_ == everything) return false;
  double size = size_;
  CellWindow next = window_;
  while (next == window_) {
    size = next_domain_size(params_, size);
    next = window_for(size);
  }
  size_ = size;
  window_ = next;
  return true;
}

bool DomainGrowth::adopt(int nx, int ny, double x_min, double y_min) {
  const int i = static_cast<int>(std::lround((x_min - full_.x_min) / full_.dx));
  const int j = static_cast<int>(std::lround((y_min - full_.y_min) / full_.dy));
  const CellWindow target{i, i + nx, j, j + ny};
  const CellWindow everything{0, full_.nx, 0, full_.ny};
  for (double size = params_.initial_size;; size = next_domain_size(params_, size)) {
    const CellWindow w = window_for(size);
    if (w == target) {
      size_ = size;
      window_ = w;
      return true;
    }
    if (w == everything) return false;
  }
}

bool disturbance_near_edge(const GridGeometry& g, const ConservedFields& u,
                           const Conserved& ambient, double threshold, int margin,
                           const std::array<bool, 4>& sides) {
  const double density_tolerance = threshold * std::abs(ambient.density);
  const double energy_tolerance = threshold * std::abs(ambient.energy);
  auto disturbed = [&](int i, int j) {
    const std::size_t k = g.index(i, j);
    return std::abs(u.density[k] - ambient.density) > density_tolerance ||
           std::abs(u.energy[k] - ambient.energy) > energy_tolerance;
  };
  const int mx = std::min(margin, g.nx), my = std::min(margin, g.ny);
  for (int j = 0; j < g.ny; ++j) {
    const bool edge_row = (sides[static_cast<int>(Side::y_low)] && j < my) ||
                          (sides[static_cast<int>(Side::y_high)] && j >= g.ny - my);
    if (edge_row) {
      for (int i = 0; i < g.nx; ++i) {
        if (disturbed(i, j)) return true;
      }
      continue;
    }
    if (sides[static_cast<int>(Side::x_low)]) {
      for (int i = 0; i < mx; ++i) {
        if (disturbed(i, j)) return true;
      }
    }
    if (sides[static_cast<int>(Side::x_high)]) {
      for (int i = g.nx - mx; i < g.nx; ++i) {
        if (disturbed(i, j)) return true;
      }
    }
  }
  return false;
}

}  // namespace blast
