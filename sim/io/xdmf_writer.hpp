// states.xdmf: the XDMF sidecar that lets ParaView and VisIt open a run's state files as one
// time series of grid + particles. The form follows what ParaView 5.11's legacy and Xdmf3
// readers were checked to open (../shared/reference/rendering-and-io-facts.md):
//   - a temporal collection of spatial collections (grid, particles), each with its <Time>;
//   - the grid as 3DCoRectMesh, Dimensions "2 ny+1 nx+1" (one cell thick), ORIGIN_DXDYDZ
//     geometry, cell attributes of Dimensions "1 ny nx" pointing at the [ny][nx] datasets;
//   - particles as Polyvertex with an explicit connectivity (/particles/vertex_index) and XY
//     geometry from the [N][2] positions;
//   - HDF5 paths written "./state_000000.h5:/grid/density" (Xdmf3 mis-resolves bare names).
// Dimensions, origin and spacing are slowest first (z y x).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/state_file.hpp"

namespace blast {

/// One state of the series: its file name (relative to states.xdmf) and its header.
struct XdmfState {
  std::string file_name;  ///< "state_000123.h5"
  StateHeader header;
};

/// The XDMF text for `states` (in time order). Datasets that XDMF cannot show (other types or
/// shapes) are left out; a state without particles, or with none, has no particle grid.
[[nodiscard]] std::string xdmf_text(const std::vector<XdmfState>& states);

/// Writes xdmf_text(states) to `path` atomically.
void write_xdmf(const std::filesystem::path& path, const std::vector<XdmfState>& states);

}  // namespace blast
