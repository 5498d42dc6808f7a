// See regrid.hpp.
#include "domain/regrid.hpp"

#include <algorithm>
#include <stdexcept>

namespace blast {

void carry_into_larger_grid(const GridGeometry& from, const ConservedFields& f,
                            const GridGeometry& to, ConservedFields& t, int offset_i, int offset_j,
                            const Conserved& ambient) {
  if (offset_i < 0 || offset_j < 0 || offset_i + from.nx > to.nx || offset_j + from.ny > to.ny) {
    throw std::invalid_argument("carry_into_larger_grid: the new grid does not hold the old one");
  }
  t.resize(to.size());
  const std::pair<const CellField*, CellField*> fields[] = {{&f.density, &t.density},
                                                           {&f.momentum_x, &t.momentum_x},
                                                           {&f.momentum_y, &t.momentum_y},
                                                           {&f.energy, &t.energy}};
  const double values[] = {ambient.density, ambient.momentum_x, ambient.momentum_y,
                           ambient.energy};
  for (int v = 0; v < 4; ++v) {
    const CellField& source = *fields[v].first;
    CellField& target = *fields[v].second;
    for (int j = 0; j < to.ny; ++j) {
      std::fill_n(target.begin() + static_cast<std::ptrdiff_t>(to.index(0, j)), to.nx, values[v]);
    }
    for (int j = 0; j < from.ny; ++j) {
      std::copy_n(source.begin() + static_cast<std::ptrdiff_t>(from.index(0, j)), from.nx,
                  target.begin() + static_cast<std::ptrdiff_t>(to.index(offset_i, j + offset_j)));
    }
  }
}

}  // namespace blast
