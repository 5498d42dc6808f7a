// The check that keeps numerics from failing silently: after every step, every interior cell
// must have a finite, positive density and pressure.
#pragma once

#include <optional>
#include <string>

#include "eos/ideal_gas.hpp"
#include "fvm/grid.hpp"

namespace blast {

/// The first bad cell found (lowest j, then i), with its state.
struct BadCell {
  int i = 0, j = 0;
  double x = 0.0, y = 0.0;
  Primitive state;
  long bad_cells = 0;  ///< how many interior cells are bad in all
  [[nodiscard]] std::string describe() const;
};

/// Whether every interior cell has a finite, positive density and pressure: the quick test the
/// solver makes after every step (no division: p > 0 is 2 rho E > |rho u|^2 for rho > 0).
[[nodiscard]] bool all_interior_physical(const GridGeometry& geometry,
                                         const ConservedFields& fields);

/// Returns the first interior cell whose density or pressure is not finite and positive.
[[nodiscard]] std::optional<BadCell> find_bad_cell(const GridGeometry& geometry,
                                                   const ConservedFields& fields,
                                                   const IdealGas& gas);

}  // namespace blast
