// See symmetry.hpp.
#include "domain/symmetry.hpp"

namespace blast {

Domain simulated_domain(const Domain& domain) {
  if (domain.symmetry != DomainSymmetry::quadrant) return domain;
  Domain quadrant = domain;
  // The parser checked that the centre lies on a cell face (an even number of cells per axis),
  // so the quadrant's cells are exactly the full domain's upper-right cells.
  quadrant.x_min = 0.5 * (domain.x_min + domain.x_max);
  quadrant.y_min = 0.5 * (domain.y_min + domain.y_max);
  quadrant.boundary[static_cast<int>(Side::x_low)] = BoundaryKind::reflect;
  quadrant.boundary[static_cast<int>(Side::y_low)] = BoundaryKind::reflect;
  quadrant.symmetry = DomainSymmetry::none;
  return quadrant;
}

int symmetry_copies(const Domain& domain) {
  return domain.symmetry == DomainSymmetry::quadrant ? 4 : 1;
}

}  // namespace blast
