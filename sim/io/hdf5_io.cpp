// See hdf5_io.hpp.
#include "io/hdf5_io.hpp"

#include <algorithm>
#include <numeric>

#include "io/hdf5_handles.hpp"

namespace blast::hdf5 {
namespace {

/// Chunks of about 1 MiB, whole rows (all but the slowest dimension) each: large enough that
/// per-chunk overhead vanishes, small enough for HDF5's default chunk cache.
constexpr std::size_t k_chunk_bytes = 1 << 20;

Shape chunk_shape(const Shape& shape, std::size_t element_size) {
  Shape chunk = shape;
  std::size_t row = element_size;
  for (std::size_t k = 1; k < shape.size(); ++k) row *= static_cast<std::size_t>(shape[k]);
  chunk[0] = std::clamp<hsize_t>(k_chunk_bytes / std::max<std::size_t>(row, 1), 1, shape[0]);
  return chunk;
}

hsize_t element_count(const Shape& shape) {
  return std::accumulate(shape.begin(), shape.end(), hsize_t{1}, std::multiplies<>());
}

std::string attribute_label(const std::string& where, const std::string& name) {
  return "attribute '" + name + "' of " + where;
}

/// Opens an attribute, checks its class (any of `classes`) and element count.
Attribute open_attribute(hid_t object, const std::string& where, const std::string& name,
                         std::initializer_list<H5T_class_t> classes, std::size_t count) {
  const std::string label = attribute_label(where, name);
  if (!has_attribute(object, where, name)) throw Error("missing " + label);
  Attribute attribute =
      checked<Attribute>(H5Aopen(object, name.c_str(), H5P_DEFAULT), "open " + label);
  Datatype type = checked<Datatype>(H5Aget_type(attribute.get()), "read the type of " + label);
  const H5T_class_t type_class = H5Tget_class(type.get());
  if (std::find(classes.begin(), classes.end(), type_class) == classes.end()) {
    throw Error(label + " has the wrong type (HDF5 type class " + std::to_string(type_class) + ")");
  }
  Dataspace space = checked<Dataspace>(H5Aget_space(attribute.get()), "read " + label);
  const hssize_t points = H5Sget_simple_extent_npoints(space.get());
  if (points != static_cast<hssize_t>(count)) {
    throw Error(label + " has " + std::to_string(points) + " values, expected " +
                std::to_string(count));
  }
  return attribute;
}

void write_numeric_attribute(hid_t object, const std::string& name, hid_t memory_type,
                             hid_t file_type, const void* data, std::size_t count, bool scalar) {
  const hsize_t dims[1] = {count};
  Dataspace space = checked<Dataspace>(
      scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, dims, nullptr), "create a dataspace");
  Attribute attribute = checked<Attribute>(
      H5Acreate2(object, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
      "create attribute '" + name + "'");
  check(H5Awrite(attribute.get(), memory_type, data), "write attribute '" + name + "'");
}

}  // namespace

bool exists(hid_t file, const std::string& path) {
  std::size_t at = 0;
  while (at != std::string::npos && at < path.size()) {
    const std::size_t next = path.find('/', at + 1);
    const std::string prefix = path.substr(0, next);
    if (prefix != "/") {
      const htri_t link = H5Lexists(file, prefix.c_str(), H5P_DEFAULT);
      if (link < 0) fail("look up " + prefix);
      if (link == 0) return false;
    }
    at = next;
  }
  const htri_t object = H5Oexists_by_name(file, path.c_str(), H5P_DEFAULT);
  if (object < 0) fail("look up " + path);
  return object > 0;
}

void write_attribute(hid_t object, const std::string& name, double value) {
  write_numeric_attribute(object, name, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, &value, 1, true);
}

void write_attribute(hid_t object, const std::string& name, std::int64_t value) {
  write_numeric_attribute(object, name, H5T_NATIVE_INT64, H5T_STD_I64LE, &value, 1, true);
}

void write_attribute(hid_t object, const std::string& name, const std::vector<double>& values) {
  write_numeric_attribute(object, name, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, values.data(),
                          values.size(), false);
}

void write_attribute(hid_t object, const std::string& name,
                     const std::vector<std::int64_t>& values) {
  write_numeric_attribute(object, name, H5T_NATIVE_INT64, H5T_STD_I64LE, values.data(),
                          values.size(), false);
}

void write_attribute(hid_t object, const std::string& name, std::string_view text) {
  // Variable-length UTF-8: h5py gives it back as str, ParaView ignores it.
  Datatype type = checked<Datatype>(H5Tcopy(H5T_C_S1), "copy a string type");
  check(H5Tset_size(type.get(), H5T_VARIABLE), "make a variable-length string type");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "make a UTF-8 string type");
  Dataspace space = checked<Dataspace>(H5Screate(H5S_SCALAR), "create a dataspace");
  Attribute attribute = checked<Attribute>(
      H5Acreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
      "create attribute '" + name + "'");
  const std::string copy(text);  // null-terminated
  const char* pointer = copy.c_str();
  check(H5Awrite(attribute.get(), type.get(), &pointer), "write attribute '" + name + "'");
}

bool has_attribute(hid_t object, const std::string& where, const std::string& name) {
  const htri_t found = H5Aexists(object, name.c_str());
  if (found < 0) fail("read the attributes of " + where);
  return found > 0;
}

std::vector<double> read_reals(hid_t object, const std::string& where, const std::string& name,
                               std::size_t count) {
  Attribute attribute = open_attribute(object, where, name, {H5T_FLOAT, H5T_INTEGER}, count);
  std::vector<double> values(count);
  check(H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, values.data()),
        "read " + attribute_label(where, name));
  return values;
}

std::vector<std::int64_t> read_integers(hid_t object, const std::string& where,
                                        const std::string& name, std::size_t count) {
  Attribute attribute = open_attribute(object, where, name, {H5T_INTEGER}, count);
  std::vector<std::int64_t> values(count);
  check(H5Aread(attribute.get(), H5T_NATIVE_INT64, values.data()),
        "read " + attribute_label(where, name));
  return values;
}

double read_real(hid_t object, const std::string& where, const std::string& name) {
  return read_reals(object, where, name, 1)[0];
}

std::int64_t read_integer(hid_t object, const std::string& where, const std::string& name) {
  return read_integers(object, where, name, 1)[0];
}

std::string read_string(hid_t object, const std::string& where, const std::string& name) {
  const std::string label = attribute_label(where, name);
  Attribute attribute = open_attribute(object, where, name, {H5T_STRING}, 1);
  Datatype file_type = checked<Datatype>(H5Aget_type(attribute.get()), "read " + label);
  Datatype memory_type = checked<Datatype>(H5Tcopy(H5T_C_S1), "copy a string type");
  check(H5Tset_cset(memory_type.get(), H5Tget_cset(file_type.get())), "read " + label);
  if (H5Tis_variable_str(file_type.get()) > 0) {
    check(H5Tset_size(memory_type.get(), H5T_VARIABLE), "read " + label);
    char* pointer = nullptr;
    check(H5Aread(attribute.get(), memory_type.get(), &pointer), "read " + label);
    std::string text = pointer ? pointer : "";
    H5free_memory(pointer);
    return text;
  }
  const std::size_t size = H5Tget_size(file_type.get());
  std::string buffer(size + 1, '\0');
  check(H5Tset_size(memory_type.get(), size + 1), "read " + label);
  check(H5Aread(attribute.get(), memory_type.get(), buffer.data()), "read " + label);
  buffer.resize(buffer.find('\0'));
  return buffer;
}

void write_dataset(hid_t group, const std::string& name, const Shape& shape, hid_t memory_type,
                   hid_t file_type, std::size_t element_size, const void* data,
                   const DatasetOptions& options, const MemorySelection* memory) {
  const std::string what = "write dataset '" + name + "'";
  const int rank = static_cast<int>(shape.size());
  Dataspace file_space =
      checked<Dataspace>(H5Screate_simple(rank, shape.data(), nullptr), "create a dataspace");
  PropertyList create =
      checked<PropertyList>(H5Pcreate(H5P_DATASET_CREATE), "create a property list");
  check(H5Pset_fill_time(create.get(), H5D_FILL_TIME_NEVER), what);
  const hsize_t count = element_count(shape);
  if (count > 0 && (options.checksum || options.gzip_level > 0)) {
    const Shape chunk = chunk_shape(shape, element_size);
    check(H5Pset_chunk(create.get(), rank, chunk.data()), what);
    if (options.gzip_level > 0) {
      check(H5Pset_shuffle(create.get()), what);
      check(H5Pset_deflate(create.get(), static_cast<unsigned>(options.gzip_level)), what);
    }
    // Last, so that the checksum covers the bytes on disk and is verified before inflating.
    if (options.checksum) check(H5Pset_fletcher32(create.get()), what);
  }
  Dataset dataset = checked<Dataset>(H5Dcreate2(group, name.c_str(), file_type, file_space.get(),
                                                H5P_DEFAULT, create.get(), H5P_DEFAULT),
                                     "create dataset '" + name + "'");
  if (count == 0) return;
  Dataspace memory_space;
  if (memory) {
    memory_space = checked<Dataspace>(H5Screate_simple(rank, memory->dims.data(), nullptr),
                                      "create a dataspace");
    check(H5Sselect_hyperslab(memory_space.get(), H5S_SELECT_SET, memory->start.data(), nullptr,
                              shape.data(), nullptr),
          what);
  }
  check(H5Dwrite(dataset.get(), memory_type, memory ? memory_space.get() : H5S_ALL, H5S_ALL,
                 H5P_DEFAULT, data),
        what);
}

Shape dataset_shape(hid_t file, const std::string& path) {
  if (!exists(file, path)) throw Error("missing dataset " + path);
  Dataset dataset =
      checked<Dataset>(H5Dopen2(file, path.c_str(), H5P_DEFAULT), "open dataset " + path);
  Dataspace space = checked<Dataspace>(H5Dget_space(dataset.get()), "read the shape of " + path);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) fail("read the shape of " + path);
  Shape shape(static_cast<std::size_t>(rank));
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), shape.data(), nullptr);
  return shape;
}

H5T_class_t dataset_class(hid_t file, const std::string& path) {
  Dataset dataset =
      checked<Dataset>(H5Dopen2(file, path.c_str(), H5P_DEFAULT), "open dataset " + path);
  Datatype type = checked<Datatype>(H5Dget_type(dataset.get()), "read the type of " + path);
  return H5Tget_class(type.get());
}

void read_dataset(hid_t file, const std::string& path, const Shape& shape, H5T_class_t expected,
                  hid_t memory_type, void* out, const MemorySelection* memory) {
  const Shape actual = dataset_shape(file, path);
  if (actual != shape) {
    throw Error("dataset " + path + " has shape " + shape_text(actual) + ", expected " +
                shape_text(shape));
  }
  if (dataset_class(file, path) != expected) {
    throw Error("dataset " + path + " is not of " +
                (expected == H5T_FLOAT ? "a floating-point" : "an integer") + " type");
  }
  if (element_count(shape) == 0) return;
  Dataset dataset =
      checked<Dataset>(H5Dopen2(file, path.c_str(), H5P_DEFAULT), "open dataset " + path);
  Dataspace memory_space;
  if (memory) {
    memory_space = checked<Dataspace>(
        H5Screate_simple(static_cast<int>(shape.size()), memory->dims.data(), nullptr),
        "create a dataspace");
    check(H5Sselect_hyperslab(memory_space.get(), H5S_SELECT_SET, memory->start.data(), nullptr,
                              shape.data(), nullptr),
          "read dataset " + path);
  }
  check(H5Dread(dataset.get(), memory_type, memory ? memory_space.get() : H5S_ALL, H5S_ALL,
                H5P_DEFAULT, out),
        "read dataset " + path);
}

std::string shape_text(const Shape& shape) {
  std::string text;
  for (hsize_t n : shape) {
    text += '[';
    text += std::to_string(n);
    text += ']';
  }
  return text.empty() ? "scalar" : text;
}

}  // namespace blast::hdf5
