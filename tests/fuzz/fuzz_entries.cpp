// See fuzz_entries.hpp.
#include "fuzz_entries.hpp"

#include <hdf5.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string_view>

#include "io/saved_state.hpp"
#include "io/state_reader.hpp"
#include "scene/scene_parser.hpp"

namespace blast::fuzz {
namespace {

/// An accepted input broke a promise of the reader: a finding, whatever the compiler.
[[noreturn]] void broken(const std::string& what) {
  throw std::logic_error("fuzz invariant broken: " + what);
}

template <class V>
void require_size(const V& values, std::size_t n, const char* name) {
  if (values.size() != n) broken(std::string(name) + " has the wrong number of values");
}

void check_loaded(const StateHeader& header, const LoadedState& state) {
  const StateSnapshot& s = state.snapshot;
  if (header.grid.has_value() != s.grid.has_value()) broken("header and state disagree on /grid");
  if (s.grid) {
    const auto& g = *s.grid;
    const std::size_t cells = static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny);
    require_size(g.density, cells, "density");
    require_size(g.momentum_x, cells, "momentum_x");
    require_size(g.momentum_y, cells, "momentum_y");
    require_size(g.energy, cells, "energy");
    if (!g.region.empty()) require_size(g.region, cells, "region");
    for (const NamedGridField& f : state.extra_grid_fields) require_size(f.values, cells, "extra");
  }
  if (s.particles) {
    const auto& p = *s.particles;
    if (!header.particle_count || *header.particle_count != p.id.size()) {
      broken("header and state disagree on the particle count");
    }
    const std::size_t n = p.id.size();
    require_size(p.position_x, n, "position_x");
    require_size(p.position_y, n, "position_y");
    require_size(p.velocity_x, n, "velocity_x");
    require_size(p.velocity_y, n, "velocity_y");
    require_size(p.density, n, "density");
    require_size(p.pressure, n, "pressure");
    require_size(p.internal_energy, n, "internal_energy");
    require_size(p.mass, n, "mass");
    require_size(p.smoothing_length, n, "smoothing_length");
    require_size(p.region, n, "region");
  }
}

std::filesystem::path scratch_file() {
  return std::filesystem::temp_directory_path() /
         ("blast-fuzz-state-" + std::to_string(::getpid()) + ".h5");
}

}  // namespace

bool scene_input(std::span<const std::uint8_t> bytes) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  Scene scene;
  try {
    scene = parse_scene(text, "fuzz.toml");
  } catch (const SceneError&) {
    return false;
  }
  // The resolved scene is what `blast run` records and `--resolved` prints; it must parse.
  const std::string resolved = resolved_scene_toml(scene);
  try {
    (void)parse_scene(resolved, "resolved.toml");
  } catch (const SceneError& e) {
    broken(std::string("the resolved scene does not parse back:\n") + e.what() + "\n" + resolved);
  }
  return true;
}

bool state_input(std::span<const std::uint8_t> bytes) {
  static const std::filesystem::path path = scratch_file();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error("cannot write the scratch file " + path.string());
  }
  StateHeader header;
  LoadedState state;
  bool accepted = true;
  try {
    header = read_state_header(path);
    state = read_state_file(path);
  } catch (const StateFileError&) {
    accepted = false;
  }
  // The reader's RAII handles close everything on every path, the error paths included: an
  // identifier left open would keep the file (and its caches) open for the rest of the run.
  // (Leak checkers cannot see this: HDF5 keeps what it allocates for an open identifier
  // reachable.)
  if (const ssize_t open = H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL); open != 0) {
    broken(std::to_string(open) + " HDF5 identifiers left open after reading");
  }
  if (!accepted) return false;
  check_loaded(header, state);
  // What replay does with it: ghost cells filled by the boundary conditions, totals summed.
  const SavedState saved(std::move(state), Domain{}, 2);
  (void)saved.totals();
  (void)saved.grid();
  (void)saved.particles();
  return true;
}

}  // namespace blast::fuzz
