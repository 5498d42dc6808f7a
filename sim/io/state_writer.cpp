// See state_writer.hpp.
#include "io/state_writer.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "io/hdf5_handles.hpp"
#include "io/hdf5_io.hpp"
#include "io/run_log.hpp"

namespace blast {
namespace {

using hdf5::Shape;

void write_root(hid_t file, const StateRecord& r) {
  const StateMetadata& m = r.metadata;
  hdf5::write_attribute(file, "format_version", k_state_format_version);
  hdf5::write_attribute(file, "time", r.time);
  hdf5::write_attribute(file, "step", static_cast<std::int64_t>(r.step));
  hdf5::write_attribute(file, "dt", r.dt);
  if (r.growth_reference_dt) {
    hdf5::write_attribute(file, "growth_reference_dt", *r.growth_reference_dt);
  }
  hdf5::write_attribute(file, "gamma", r.gamma);
  hdf5::write_attribute(file, "scene", std::string_view(m.scene_text));
  hdf5::write_attribute(file, "scene_name", std::string_view(m.scene_name));
  hdf5::write_attribute(file, "method", std::string_view(m.method));
  hdf5::write_attribute(file, "code_version", std::string_view(m.code_version));
  hdf5::write_attribute(file, "build", std::string_view(m.build));
  hdf5::write_attribute(file, "threads", m.threads);
}

void write_grid(hid_t file, const StateRecord& r, const StateWriteOptions& options) {
  const GridGeometry& g = *r.grid->geometry;
  const ConservedFields& u = *r.grid->conserved;
  hdf5::Group group = hdf5::checked<hdf5::Group>(
      H5Gcreate2(file, "/grid", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create /grid");
  hdf5::write_attribute(group.get(), "origin", std::vector<double>{g.x_min, g.y_min});
  hdf5::write_attribute(group.get(), "cell_size", std::vector<double>{g.dx, g.dy});
  hdf5::write_attribute(group.get(), "shape", std::vector<std::int64_t>{g.ny, g.nx});
  hdf5::write_attribute(group.get(), "gamma", r.gamma);

  const hdf5::DatasetOptions data{options.gzip_level, options.checksum};
  const Shape shape{static_cast<hsize_t>(g.ny), static_cast<hsize_t>(g.nx)};
  const std::size_t cells = static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny);
  // The interior rows gathered into one contiguous buffer: HDF5 is several times slower when it
  // gathers a strided memory selection into chunks itself.
  std::vector<double> interior(cells);
  const CellField* conserved[] = {&u.density, &u.momentum_x, &u.momentum_y, &u.energy};
  for (int k = 0; k < 4; ++k) {
#pragma omp parallel for schedule(static)
    for (int j = 0; j < g.ny; ++j) {
      std::copy_n(conserved[k]->data() + g.index(0, j), g.nx,
                  interior.data() + static_cast<std::size_t>(j) * g.nx);
    }
    hdf5::write_dataset(group.get(), k_conserved_grid_fields[k], shape, interior.data(), data);
  }
  if (r.grid->region && r.grid->region->size() == cells) {
    hdf5::write_dataset(group.get(), "region", shape, r.grid->region->data(), data);
  } else {
    // A method without SPH regions: every cell is FVM only (the schema stays the same).
    const std::vector<std::int8_t> fvm_only(cells, static_cast<std::int8_t>(CellRegion::fvm_only));
    hdf5::write_dataset(group.get(), "region", shape, fvm_only.data(), data);
  }
  if (options.primitives) {
    const IdealGas gas{r.gamma};
    std::vector<double> velocity_x(cells), velocity_y(cells), pressure(cells);
#pragma omp parallel for schedule(static)
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t k = g.index(i, j);
        const Primitive q =
            gas.to_primitive({u.density[k], u.momentum_x[k], u.momentum_y[k], u.energy[k]});
        const std::size_t o = static_cast<std::size_t>(j) * g.nx + i;
        velocity_x[o] = q.velocity_x;
        velocity_y[o] = q.velocity_y;
        pressure[o] = q.pressure;
      }
    }
    const std::vector<double>* primitive[] = {&velocity_x, &velocity_y, &pressure};
    for (int k = 0; k < 3; ++k) {
      hdf5::write_dataset(group.get(), k_primitive_grid_fields[k], shape, primitive[k]->data(),
                          data);
    }
  }
}

void write_particles(hid_t file, const StateRecord& r, const StateWriteOptions& options) {
  const ParticleView& p = *r.particles;
  hdf5::Group group = hdf5::checked<hdf5::Group>(
      H5Gcreate2(file, "/particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create /particles");
  hdf5::write_attribute(group.get(), "gamma", r.gamma);
  if (p.next_id >= 0) hdf5::write_attribute(group.get(), "next_id", p.next_id);
  const hdf5::DatasetOptions data{options.gzip_level, options.checksum};
  const std::size_t n = p.count;
  const Shape vector{static_cast<hsize_t>(n), 2}, scalar{static_cast<hsize_t>(n)};
  std::vector<double> pairs(2 * n);
  auto write_pairs = [&](const char* name, const double* x, const double* y) {
    for (std::size_t k = 0; k < n; ++k) {
      pairs[2 * k] = x[k];
      pairs[2 * k + 1] = y[k];
    }
    hdf5::write_dataset(group.get(), name, vector, pairs.data(), data);
  };
  hdf5::write_dataset(group.get(), "id", scalar, p.id, data);
  write_pairs("position", p.position_x, p.position_y);
  write_pairs("velocity", p.velocity_x, p.velocity_y);
  const double* scalars[] = {p.density, p.pressure, p.internal_energy, p.mass, p.smoothing_length};
  for (int k = 0; k < 5; ++k) {
    hdf5::write_dataset(group.get(), k_particle_scalar_fields[k], scalar, scalars[k], data);
  }
  hdf5::write_dataset(group.get(), "region", scalar, p.region, data);
  std::vector<std::int32_t> vertex_index(n);
  for (std::size_t k = 0; k < n; ++k) vertex_index[k] = static_cast<std::int32_t>(k);
  hdf5::write_dataset(group.get(), "vertex_index", scalar, vertex_index.data(), data);
}

void write_file(const std::filesystem::path& path, const StateRecord& record,
                const StateWriteOptions& options) {
  // Format 1.8 objects (superblock 2, object headers 2): their metadata carries checksums, so
  // a corrupted header is an error on opening. Every HDF5 since 1.8 reads them.
  hdf5::PropertyList access =
      hdf5::checked<hdf5::PropertyList>(H5Pcreate(H5P_FILE_ACCESS), "create a property list");
  hdf5::check(H5Pset_libver_bounds(access.get(), H5F_LIBVER_V18, H5F_LIBVER_V18),
              "choose the file format");
  hdf5::File file = hdf5::checked<hdf5::File>(
      H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), "create the file");
  write_root(file.get(), record);
  if (record.grid) write_grid(file.get(), record, options);
  if (record.particles) write_particles(file.get(), record, options);
  hdf5::check(H5Fflush(file.get(), H5F_SCOPE_LOCAL), "flush the file");
}

}  // namespace

StateRecord state_record(const RunView& view) {
  StateRecord r;
  r.metadata.scene_text = view.scene.source_text;
  r.metadata.scene_name = view.scene.name;
  r.metadata.method = view.simulation.method_name();
  r.metadata.code_version = code_version();
  r.metadata.build = build_description();
  r.metadata.threads = omp_get_max_threads();
  r.time = view.time;
  r.step = view.step;
  r.dt = view.dt;
  r.growth_reference_dt = view.growth_reference_dt;
  r.gamma = view.simulation.gas().gamma;
  r.grid = view.simulation.grid();
  r.particles = view.simulation.particles();
  return r;
}

void write_state_file(const std::filesystem::path& path, const StateRecord& record,
                      const StateWriteOptions& options) {
  std::filesystem::path temporary = path;
  temporary += ".tmp." + std::to_string(::getpid());
  const hdf5::QuietErrors quiet;
  try {
    write_file(temporary, record, options);
  } catch (const std::exception& e) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error(path.string() + ": " + e.what());
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw std::runtime_error("cannot rename into " + path.string() + ": " + error.message());
  }
}

}  // namespace blast
