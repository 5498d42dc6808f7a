// Carrying a grid's state into a larger grid of the same cells (the growing domain, paper sec.
// 5.1: "the previous data was then loaded into the larger simulation"). The old cells are copied
// bit for bit, the new ones are ambient gas: the totals grow by exactly the ambient gas added
// (to the rounding of the sums), and the solution is the one the large grid would have had,
// as long as no disturbance had reached the old edges.
#pragma once

#include "eos/ideal_gas.hpp"
#include "fvm/grid.hpp"

namespace blast {

/// Interior cell (i, j) of `from` becomes interior cell (i + offset_i, j + offset_j) of `to`, bit
/// for bit; every other interior cell of `to` gets `ambient`. `to` must hold `from` (the
/// offsets >= 0 and the shifted cells inside); `to_fields` is resized to `to`. Ghost cells are
/// left at zero for the boundary fill.
void carry_into_larger_grid(const GridGeometry& from, const ConservedFields& from_fields,
                            const GridGeometry& to, ConservedFields& to_fields, int offset_i,
                            int offset_j, const Conserved& ambient);

}  // namespace blast
