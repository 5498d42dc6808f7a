// RAII for the identifiers (hid_t) of the HDF5 C library, and the checks around its calls:
// every handle closes itself, every failed call throws hdf5::Error saying what was being done
// and what HDF5 itself reported. The C API is used, not HDF5's C++ API (one ABI, fewer
// surprises across Debian releases). Only sim/io/*.cpp and the io tests include this header.
#pragma once

#include <hdf5.h>

#include <stdexcept>
#include <string>
#include <utility>

namespace blast::hdf5 {

/// A failed HDF5 call: "cannot <what> (HDF5: <innermost message of its error stack>)".
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Owns one hid_t and closes it with `Close` (H5Fclose, H5Dclose, ...). Move-only.
template <herr_t (*Close)(hid_t)>
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
    }
    return *this;
  }
  ~Handle() { reset(); }

  [[nodiscard]] hid_t get() const { return id_; }
  [[nodiscard]] bool valid() const { return id_ >= 0; }
  void reset() noexcept {
    if (id_ >= 0) Close(id_);
    id_ = H5I_INVALID_HID;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
};

using File = Handle<H5Fclose>;
using Group = Handle<H5Gclose>;
using Dataset = Handle<H5Dclose>;
using Dataspace = Handle<H5Sclose>;
using Attribute = Handle<H5Aclose>;
using PropertyList = Handle<H5Pclose>;
using Datatype = Handle<H5Tclose>;

/// The innermost description on HDF5's current error stack ("truncated file: eof = 96, ..."),
/// empty if the stack is empty. Call right after the failing call.
[[nodiscard]] std::string error_stack_detail();

/// Throws Error("cannot <what> (HDF5: ...)").
[[noreturn]] void fail(const std::string& what);

/// Takes ownership of `id`; throws when the call that made it failed.
template <class H>
[[nodiscard]] H checked(hid_t id, const std::string& what) {
  if (id < 0) fail(what);
  return H(id);
}

/// Throws when `status` reports a failure.
inline void check(herr_t status, const std::string& what) {
  if (status < 0) fail(what);
}

/// Asks HDF5 not to shut itself down at exit (once, before its first use): after a metadata
/// checksum failure HDF5 1.10 cannot free its caches and prints "infinite loop closing library"
/// at exit. Every file is closed by its handle before then, so nothing is lost.
void skip_library_shutdown();

/// While alive, HDF5 prints nothing on errors (they become exceptions with our own messages);
/// restores the previous handler afterwards.
class QuietErrors {
 public:
  QuietErrors() {
    skip_library_shutdown();
    H5Eget_auto2(H5E_DEFAULT, &function_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;
  ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, function_, data_); }

 private:
  H5E_auto2_t function_ = nullptr;
  void* data_ = nullptr;
};

}  // namespace blast::hdf5
