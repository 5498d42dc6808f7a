// The growing domain of the stand-alone baselines (Myers et al. 2024, sec. 5.1): "each problem
// began with a 10-m by 10-m domain until the shock wave approached the edges ... the simulation
// was re-initialized with a larger domain" (+5 m to 50 m, +10 m to 100 m, +25 m after). Here the
// domain is a window of whole cells of the simulated domain's grid (domain/symmetry.hpp), centred
// on the blast, so that enlarging it keeps every cell where it was (domain/regrid.hpp). "Nears
// an edge" is a disturbed cell (density or energy off the ambient gas's by more than the
// threshold) within margin_cells of a side that can still move.
#pragma once

#include <array>

#include "eos/ideal_gas.hpp"
#include "fvm/boundary.hpp"
#include "fvm/grid.hpp"
#include "scene/scene.hpp"

namespace blast {

/// The cells [i_begin, i_end) x [j_begin, j_end) of the full grid.
struct CellWindow {
  int i_begin = 0, i_end = 0, j_begin = 0, j_end = 0;
  [[nodiscard]] int nx() const { return i_end - i_begin; }
  [[nodiscard]] int ny() const { return j_end - j_begin; }
  friend bool operator==(const CellWindow&, const CellWindow&) = default;
};

/// The side length that follows `size` on the schedule: size + increments[k] for the first k
/// with size < limits[k], else size + the last increment.
[[nodiscard]] double next_domain_size(const DomainGrowthParams& params, double size);

class DomainGrowth {
 public:
  /// `full`: the grid of the whole simulated domain (make_geometry), where growth ends, and
  /// `full_boundaries` its sides; `center`: the blast centre.
  DomainGrowth(const DomainGrowthParams& params, const GridGeometry& full,
               const BoundarySet& full_boundaries, std::array<double, 2> center);

  [[nodiscard]] const CellWindow& window() const { return window_; }
  /// The scheduled side length the window was made for (the window is rounded out to cells).
  [[nodiscard]] double size() const { return size_; }
  /// The grid of the current window, with the full grid's ghost cells and cell size.
  [[nodiscard]] GridGeometry geometry() const;
  /// Outflow on sides inside the full domain (the paper's open boundaries), the full domain's
  /// own kind on sides that reached it (e.g. a quadrant's mirror walls).
  [[nodiscard]] BoundarySet boundaries() const;
  /// Per side (Side order): whether it is short of the full domain's edge.
  [[nodiscard]] std::array<bool, 4> growable_sides() const;
  /// The window of side `size` around the centre, rounded out to whole cells, clipped to the
  /// full grid.
  [[nodiscard]] CellWindow window_for(double size) const;
  /// Moves to the next scheduled size whose window is larger than the current one. Returns
  /// false (and changes nothing) when the window already is the full grid.
  bool grow();
  /// Takes the window of a saved state (nx x ny cells from (x_min, y_min)) if it is one of the
  /// schedule's windows; returns whether it is (a restart of a growing run).
  bool adopt(int nx, int ny, double x_min, double y_min);

 private:
  DomainGrowthParams params_;
  GridGeometry full_;
  BoundarySet full_boundaries_;
  std::array<double, 2> center_;
  double size_;
  CellWindow window_;
};

/// Whether a cell of the grid's interior within `margin` cells of a side marked in `sides` is
/// disturbed: its density or total energy differs from `ambient`'s by more than `threshold`
/// relative to them.
[[nodiscard]] bool disturbance_near_edge(const GridGeometry& geometry,
                                         const ConservedFields& fields, const Conserved& ambient,
                                         double threshold, int margin,
                                         const std::array<bool, 4>& sides);

}  // namespace blast
