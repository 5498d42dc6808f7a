// Typed attributes and datasets on top of the HDF5 C library, as the state files use them:
// little-endian file types, variable-length UTF-8 strings, chunked datasets with a Fletcher-32
// checksum (so that a flipped byte in the data is an error, not a silently wrong restart) and
// optional shuffle + gzip. Reading checks presence, type class and shape, and every error says
// which object was being read. Absolute object paths ("/grid/density") throughout.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace blast::hdf5 {

using Shape = std::vector<hsize_t>;

/// The memory and file types of the element types that the state files use.
template <class T>
struct TypeOf;
template <>
struct TypeOf<double> {
  static hid_t memory() { return H5T_NATIVE_DOUBLE; }
  static hid_t file() { return H5T_IEEE_F64LE; }
};
template <>
struct TypeOf<std::int64_t> {
  static hid_t memory() { return H5T_NATIVE_INT64; }
  static hid_t file() { return H5T_STD_I64LE; }
};
template <>
struct TypeOf<std::int32_t> {
  static hid_t memory() { return H5T_NATIVE_INT32; }
  static hid_t file() { return H5T_STD_I32LE; }
};
template <>
struct TypeOf<std::int8_t> {
  static hid_t memory() { return H5T_NATIVE_INT8; }
  static hid_t file() { return H5T_STD_I8LE; }
};

/// Whether the object at an absolute path exists (every link on the way is checked).
[[nodiscard]] bool exists(hid_t file, const std::string& path);

// --- attributes ---------------------------------------------------------------------------

void write_attribute(hid_t object, const std::string& name, double value);
void write_attribute(hid_t object, const std::string& name, std::int64_t value);
void write_attribute(hid_t object, const std::string& name, std::string_view text);
void write_attribute(hid_t object, const std::string& name, const std::vector<double>& values);
void write_attribute(hid_t object, const std::string& name,
                     const std::vector<std::int64_t>& values);

/// Whether the attribute exists; throws Error when HDF5 cannot tell (a corrupted header).
[[nodiscard]] bool has_attribute(hid_t object, const std::string& where, const std::string& name);
/// Reads a numeric attribute of `count` elements (converted to the requested type); `where`
/// names the object in messages ("/", "/grid"). Throws Error when absent, not numeric, or of
/// another size.
[[nodiscard]] std::vector<double> read_reals(hid_t object, const std::string& where,
                                             const std::string& name, std::size_t count);
[[nodiscard]] std::vector<std::int64_t> read_integers(hid_t object, const std::string& where,
                                                      const std::string& name, std::size_t count);
[[nodiscard]] double read_real(hid_t object, const std::string& where, const std::string& name);
[[nodiscard]] std::int64_t read_integer(hid_t object, const std::string& where,
                                        const std::string& name);
/// A string attribute, variable- or fixed-length.
[[nodiscard]] std::string read_string(hid_t object, const std::string& where,
                                      const std::string& name);

// --- datasets -----------------------------------------------------------------------------

struct DatasetOptions {
  int gzip_level = 0;    ///< 0: no compression; 1-9: shuffle + deflate at that level
  bool checksum = true;  ///< Fletcher-32 on every chunk, verified on reading
};

/// Which part of a larger memory array holds the data: the array has `dims`, the data starts
/// at `start` and has the dataset's shape (e.g. the interior of a grid with ghost cells).
struct MemorySelection {
  Shape dims;
  Shape start;
};

/// Creates `name` in `group` with `shape`, from `data` (contiguous, row-major, or selected by
/// `memory`).
void write_dataset(hid_t group, const std::string& name, const Shape& shape, hid_t memory_type,
                   hid_t file_type, std::size_t element_size, const void* data,
                   const DatasetOptions& options, const MemorySelection* memory = nullptr);

template <class T>
void write_dataset(hid_t group, const std::string& name, const Shape& shape, const T* data,
                   const DatasetOptions& options, const MemorySelection* memory = nullptr) {
  write_dataset(group, name, shape, TypeOf<T>::memory(), TypeOf<T>::file(), sizeof(T), data,
                options, memory);
}

/// The shape of the dataset at `path`; throws Error when it is absent or not a dataset.
[[nodiscard]] Shape dataset_shape(hid_t file, const std::string& path);

/// The type class of the dataset at `path` (H5T_FLOAT, H5T_INTEGER, ...).
[[nodiscard]] H5T_class_t dataset_class(hid_t file, const std::string& path);

/// Reads the dataset at `path`, which must have `shape` and a numeric type of class `expected`
/// (values are converted to the memory type), into `out` (or into the part of a larger array
/// that `memory` selects). Throws Error naming the path on a mismatch or a failed checksum.
void read_dataset(hid_t file, const std::string& path, const Shape& shape, H5T_class_t expected,
                  hid_t memory_type, void* out, const MemorySelection* memory = nullptr);

template <class T>
void read_dataset(hid_t file, const std::string& path, const Shape& shape, T* out,
                  const MemorySelection* memory = nullptr) {
  read_dataset(file, path, shape, std::is_floating_point_v<T> ? H5T_FLOAT : H5T_INTEGER,
               TypeOf<T>::memory(), out, memory);
}

/// "[1024][1024]", for messages.
[[nodiscard]] std::string shape_text(const Shape& shape);

}  // namespace blast::hdf5
