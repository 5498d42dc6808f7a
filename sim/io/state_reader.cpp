// See state_reader.hpp.
#include "io/state_reader.hpp"

#include <cmath>
#include <fstream>

#include "io/hdf5_handles.hpp"
#include "io/hdf5_io.hpp"

namespace blast {
namespace {

using hdf5::Shape;

/// A problem with the layout or the values (as opposed to one HDF5 reports).
class LayoutError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Guards allocations against absurd shapes in foreign files.
constexpr std::uint64_t k_max_elements = std::uint64_t{1} << 33;

DatasetInfo::Type type_of(hid_t type) {
  const std::size_t size = H5Tget_size(type);
  switch (H5Tget_class(type)) {
    case H5T_FLOAT:
      return size == 8 ? DatasetInfo::Type::float64 : DatasetInfo::Type::other;
    case H5T_INTEGER:
      if (H5Tget_sign(type) != H5T_SGN_2) return DatasetInfo::Type::other;
      return size == 8   ? DatasetInfo::Type::int64
             : size == 4 ? DatasetInfo::Type::int32
             : size == 1 ? DatasetInfo::Type::int8
                         : DatasetInfo::Type::other;
    default:
      return DatasetInfo::Type::other;
  }
}

struct Listing {
  hid_t group;
  std::string prefix;
  std::vector<DatasetInfo>* out;
};

herr_t list_member(hid_t group, const char* name, const H5L_info_t*, void* data) {
  auto& listing = *static_cast<Listing*>(data);
  H5O_info_t info;
  if (H5Oget_info_by_name2(group, name, &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0) return -1;
  if (info.type != H5O_TYPE_DATASET) return 0;
  hdf5::Dataset dataset(H5Dopen2(group, name, H5P_DEFAULT));
  if (!dataset.valid()) return -1;
  hdf5::Datatype type(H5Dget_type(dataset.get()));
  hdf5::Dataspace space(H5Dget_space(dataset.get()));
  if (!type.valid() || !space.valid()) return -1;
  DatasetInfo d;
  d.path = listing.prefix + "/" + name;
  d.type = type_of(type.get());
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) return -1;
  Shape shape(static_cast<std::size_t>(rank));
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), shape.data(), nullptr);
  d.shape.assign(shape.begin(), shape.end());
  listing.out->push_back(std::move(d));
  return 0;
}

void list_datasets(hid_t file, const std::string& group_path, std::vector<DatasetInfo>& out) {
  hdf5::Group group = hdf5::checked<hdf5::Group>(H5Gopen2(file, group_path.c_str(), H5P_DEFAULT),
                                                 "open group " + group_path);
  Listing listing{group.get(), group_path, &out};
  hdf5::check(H5Literate(group.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr, list_member, &listing),
              "list the datasets of " + group_path);
}

const DatasetInfo* find(const StateHeader& h, const std::string& path) {
  for (const DatasetInfo& d : h.datasets) {
    if (d.path == path) return &d;
  }
  return nullptr;
}

std::string shape_text(const std::vector<std::uint64_t>& shape) {
  return hdf5::shape_text(Shape(shape.begin(), shape.end()));
}

/// The dataset must exist with this shape and be numeric (float when `floating`).
void require(const StateHeader& h, const std::string& path, const std::vector<std::uint64_t>& shape,
             bool floating) {
  const DatasetInfo* d = find(h, path);
  if (!d) throw LayoutError("missing dataset " + path);
  if (d->shape != shape) {
    throw LayoutError("dataset " + path + " has shape " + shape_text(d->shape) + ", expected " +
                      shape_text(shape));
  }
  const bool is_float = d->type == DatasetInfo::Type::float64;
  const bool is_integer = d->type == DatasetInfo::Type::int64 ||
                          d->type == DatasetInfo::Type::int32 || d->type == DatasetInfo::Type::int8;
  if (floating ? !is_float : !is_integer) {
    throw LayoutError("dataset " + path + " is not " +
                      (floating ? "float64" : "of a signed integer type"));
  }
}

void check_finite(double value, const std::string& what) {
  if (!std::isfinite(value)) throw LayoutError(what + " is not a finite number");
}

StateHeader read_header(hid_t file) {
  StateHeader h;
  if (!hdf5::has_attribute(file, "/", "format_version")) {
    throw LayoutError(
        "not a blast state file: no format_version attribute at / (HDF5 written by another "
        "program?)");
  }
  StateMetadata& m = h.metadata;
  m.format_version = hdf5::read_integer(file, "/", "format_version");
  if (m.format_version > k_state_format_version) {
    throw LayoutError("format_version " + std::to_string(m.format_version) +
                      " is newer than this blast reads (" + std::to_string(k_state_format_version) +
                      "); use a newer blast");
  }
  if (m.format_version < 1) {
    throw LayoutError("invalid format_version " + std::to_string(m.format_version));
  }
  h.time = hdf5::read_real(file, "/", "time");
  check_finite(h.time, "time");
  h.step = static_cast<long>(hdf5::read_integer(file, "/", "step"));
  if (h.step < 0) throw LayoutError("step " + std::to_string(h.step) + " is negative");
  h.dt = hdf5::read_real(file, "/", "dt");
  m.scene_text = hdf5::read_string(file, "/", "scene");
  m.code_version = hdf5::read_string(file, "/", "code_version");
  // Written since format 1, but not required of outside writers.
  if (hdf5::has_attribute(file, "/", "scene_name"))
    m.scene_name = hdf5::read_string(file, "/", "scene_name");
  if (hdf5::has_attribute(file, "/", "method")) m.method = hdf5::read_string(file, "/", "method");
  if (hdf5::has_attribute(file, "/", "build")) m.build = hdf5::read_string(file, "/", "build");
  if (hdf5::has_attribute(file, "/", "threads"))
    m.threads = hdf5::read_integer(file, "/", "threads");

  const bool has_grid = hdf5::exists(file, "/grid");
  const bool has_particles = hdf5::exists(file, "/particles");
  if (!has_grid && !has_particles) {
    throw LayoutError("neither /grid nor /particles: the file holds no state");
  }
  if (has_grid) {
    hdf5::Group group =
        hdf5::checked<hdf5::Group>(H5Gopen2(file, "/grid", H5P_DEFAULT), "open group /grid");
    StateSnapshot::Grid g;
    const auto origin = hdf5::read_reals(group.get(), "/grid", "origin", 2);
    const auto cell_size = hdf5::read_reals(group.get(), "/grid", "cell_size", 2);
    const auto shape = hdf5::read_integers(group.get(), "/grid", "shape", 2);
    g.x_min = origin[0], g.y_min = origin[1], g.dx = cell_size[0], g.dy = cell_size[1];
    check_finite(g.x_min, "/grid origin");
    check_finite(g.y_min, "/grid origin");
    if (!(g.dx > 0.0 && g.dy > 0.0 && std::isfinite(g.dx) && std::isfinite(g.dy))) {
      throw LayoutError("/grid cell_size must be positive");
    }
    if (shape[0] < 1 || shape[1] < 1 || shape[0] > (1 << 30) || shape[1] > (1 << 30) ||
        static_cast<std::uint64_t>(shape[0]) * static_cast<std::uint64_t>(shape[1]) >
            k_max_elements) {
      throw LayoutError("/grid shape [" + std::to_string(shape[0]) + ", " +
                        std::to_string(shape[1]) + "] is not a plausible grid");
    }
    g.ny = static_cast<int>(shape[0]);
    g.nx = static_cast<int>(shape[1]);
    h.grid = g;
    list_datasets(file, "/grid", h.datasets);
  }
  if (has_particles) {
    list_datasets(file, "/particles", h.datasets);
    const DatasetInfo* id = find(h, "/particles/id");
    if (!id) throw LayoutError("missing dataset /particles/id");
    if (id->shape.size() != 1) throw LayoutError("dataset /particles/id must be one-dimensional");
    if (id->shape[0] > k_max_elements) throw LayoutError("implausibly many particles");
    h.particle_count = id->shape[0];
  }
  return h;
}

/// gamma: the grid's (as DESIGN.md places it), else the particles', else the root's.
double read_gamma(hid_t file, const StateHeader& h) {
  const std::pair<const char*, bool> places[] = {{"/grid", h.grid.has_value()},
                                                 {"/particles", h.particle_count.has_value()}};
  for (const auto& [where, present] : places) {
    if (!present) continue;
    hdf5::Group group = hdf5::checked<hdf5::Group>(H5Gopen2(file, where, H5P_DEFAULT),
                                                   std::string("open group ") + where);
    if (hdf5::has_attribute(group.get(), where, "gamma")) {
      return hdf5::read_real(group.get(), where, "gamma");
    }
  }
  return hdf5::read_real(file, "/", "gamma");
}

void check_layout(const StateHeader& h) {
  if (h.grid) {
    const std::vector<std::uint64_t> cells{static_cast<std::uint64_t>(h.grid->ny),
                                           static_cast<std::uint64_t>(h.grid->nx)};
    for (const char* name : k_conserved_grid_fields) {
      require(h, std::string("/grid/") + name, cells, true);
    }
    if (find(h, "/grid/region")) require(h, "/grid/region", cells, false);
  }
  if (h.particle_count) {
    const std::vector<std::uint64_t> scalar{*h.particle_count}, pair{*h.particle_count, 2};
    require(h, "/particles/id", scalar, false);
    require(h, "/particles/position", pair, true);
    require(h, "/particles/velocity", pair, true);
    for (const char* name : k_particle_scalar_fields) {
      require(h, std::string("/particles/") + name, scalar, true);
    }
    require(h, "/particles/region", scalar, false);
  }
}

template <class T>
std::vector<T> read_all(hid_t file, const std::string& path, const Shape& shape) {
  std::size_t count = 1;
  for (hsize_t n : shape) count *= static_cast<std::size_t>(n);
  std::vector<T> values(count);
  hdf5::read_dataset(file, path, shape, values.data());
  return values;
}

void split_pairs(const std::vector<double>& pairs, std::vector<double>& x, std::vector<double>& y) {
  const std::size_t n = pairs.size() / 2;
  x.resize(n);
  y.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = pairs[2 * k];
    y[k] = pairs[2 * k + 1];
  }
}

LoadedState read_state(hid_t file, const StateReadOptions& options) {
  const StateHeader h = read_header(file);
  check_layout(h);
  LoadedState s;
  s.metadata = h.metadata;
  StateSnapshot& snap = s.snapshot;
  snap.time = h.time;
  snap.step = h.step;
  snap.dt = h.dt;
  if (hdf5::has_attribute(file, "/", "growth_reference_dt")) {
    snap.growth_reference_dt = hdf5::read_real(file, "/", "growth_reference_dt");
  }
  snap.gamma = read_gamma(file, h);
  if (h.grid) {
    StateSnapshot::Grid g = *h.grid;
    const Shape cells{static_cast<hsize_t>(g.ny), static_cast<hsize_t>(g.nx)};
    std::vector<double>* fields[] = {&g.density, &g.momentum_x, &g.momentum_y, &g.energy};
    for (int k = 0; k < 4; ++k) {
      *fields[k] =
          read_all<double>(file, std::string("/grid/") + k_conserved_grid_fields[k], cells);
    }
    if (find(h, "/grid/region")) g.region = read_all<std::int8_t>(file, "/grid/region", cells);
    if (options.extra_grid_fields) {
      for (const DatasetInfo& d : h.datasets) {
        const std::string name = d.path.substr(d.path.rfind('/') + 1);
        const bool conserved =
            name == "density" || name == "momentum_x" || name == "momentum_y" || name == "energy";
        if (d.path.starts_with("/grid/") && !conserved && d.type == DatasetInfo::Type::float64 &&
            d.shape == std::vector<std::uint64_t>(cells.begin(), cells.end())) {
          s.extra_grid_fields.push_back({name, read_all<double>(file, d.path, cells)});
        }
      }
    }
    snap.grid = std::move(g);
  }
  if (h.particle_count && options.particles) {
    const hsize_t n = *h.particle_count;
    StateSnapshot::Particles p;
    p.id = read_all<std::int64_t>(file, "/particles/id", {n});
    split_pairs(read_all<double>(file, "/particles/position", {n, 2}), p.position_x, p.position_y);
    split_pairs(read_all<double>(file, "/particles/velocity", {n, 2}), p.velocity_x, p.velocity_y);
    std::vector<double>* scalars[] = {&p.density, &p.pressure, &p.internal_energy, &p.mass,
                                      &p.smoothing_length};
    for (int k = 0; k < 5; ++k) {
      *scalars[k] =
          read_all<double>(file, std::string("/particles/") + k_particle_scalar_fields[k], {n});
    }
    p.region = read_all<std::int8_t>(file, "/particles/region", {n});
    const hdf5::Group group = hdf5::checked<hdf5::Group>(
        H5Gopen2(file, "/particles", H5P_DEFAULT), "open group /particles");
    if (hdf5::has_attribute(group.get(), "/particles", "next_id")) {
      p.next_id = hdf5::read_integer(group.get(), "/particles", "next_id");
    }
    snap.particles = std::move(p);
  }
  return s;
}

/// Opens `path` read-only, with the checks that come before HDF5 is asked.
hdf5::File open_state(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw LayoutError(std::filesystem::exists(path, error) ? "not a regular file" : "no such file");
  }
  if (!std::ifstream(path, std::ios::binary)) throw LayoutError("cannot be opened for reading");
  const htri_t is_hdf5 = H5Fis_hdf5(path.c_str());
  if (is_hdf5 == 0) throw LayoutError("not an HDF5 file (no HDF5 signature)");
  return hdf5::checked<hdf5::File>(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT),
                                   "open the file (truncated or corrupted?)");
}

template <class Body>
auto guarded(const std::filesystem::path& path, Body&& body) {
  const hdf5::QuietErrors quiet;
  try {
    return body();
  } catch (const std::bad_alloc&) {
    throw StateFileError(path.string() + ": not enough memory to read it");
  } catch (const std::exception& e) {
    throw StateFileError(path.string() + ": " + e.what());
  }
}

}  // namespace

StateHeader read_state_header(const std::filesystem::path& path) {
  return guarded(path, [&] {
    hdf5::File file = open_state(path);
    StateHeader h = read_header(file.get());
    check_layout(h);
    return h;
  });
}

LoadedState read_state_file(const std::filesystem::path& path, const StateReadOptions& options) {
  return guarded(path, [&] {
    hdf5::File file = open_state(path);
    return read_state(file.get(), options);
  });
}

}  // namespace blast
