// Neighbour lists in compressed-row form, built from a CellList: for each owner particle i, every
// j != i with r_ij < support max(h_i, h_j). That is the set of pairs that interact in GSPH, where
// the force of a pair uses both grad W(h_i) and grad W(h_j) (Eq. 17), so the relation is
// symmetric: j is in i's list exactly when i is in j's (for real i and j).
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "sph/cell_list.hpp"

namespace blast::sph {

struct NeighbourList {
  std::vector<std::uint32_t> offset;  ///< owners + 1 entries: i's neighbours are
  std::vector<std::uint32_t> index;   ///< index[offset[i]] .. index[offset[i + 1] - 1]

  [[nodiscard]] std::size_t owners() const { return offset.empty() ? 0 : offset.size() - 1; }
  [[nodiscard]] std::size_t pairs() const { return index.size(); }
};

/// The intermediate arrays of build_neighbour_list, kept by a caller that builds lists every
/// step so that the step allocates (and the kernel zero-fills fresh pages) only while they grow.
struct NeighbourScratch {
  NeighbourList own;  ///< every point's gather list
  std::vector<std::vector<std::uint32_t>> gathered;  ///< per thread: its points' gather lists
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> reverse;  ///< per thread
  /// Per chunk of points: the thread that gathered it and where in that thread's buffer.
  std::vector<std::uint32_t> chunk_thread;
  std::vector<std::size_t> chunk_start;
  /// Per thread, per owner: how many reverse pairs it found (then where they go).
  std::vector<std::vector<std::uint32_t>> extra;
};

/// Lists for owners 0 .. owners - 1 among all points of `cells` (built on x, y, any cell size).
void build_neighbour_list(const CellList& cells, const double* x, const double* y, const double* h,
                          std::size_t owners, double support, NeighbourList& list,
                          NeighbourScratch& scratch);

/// As above, with scratch arrays of its own.
inline void build_neighbour_list(const CellList& cells, const double* x, const double* y,
                                 const double* h, std::size_t owners, double support,
                                 NeighbourList& list) {
  NeighbourScratch scratch;
  build_neighbour_list(cells, x, y, h, owners, support, list, scratch);
}

}  // namespace blast::sph
