// See hdf5_handles.hpp.
#include "io/hdf5_handles.hpp"

namespace blast::hdf5 {
namespace {

herr_t keep_innermost(unsigned, const H5E_error2_t* error, void* data) {
  // The walk goes from the API call down to where the error arose; the last description with
  // text is the most specific one.
  if (error->desc && *error->desc) *static_cast<std::string*>(data) = error->desc;
  return 0;
}

}  // namespace

void skip_library_shutdown() {
  static const bool done = [] {
    H5dont_atexit();  // fails harmlessly if the library is already in use
    return true;
  }();
  (void)done;
}

std::string error_stack_detail() {
  std::string detail;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, keep_innermost, &detail);
  return detail;
}

void fail(const std::string& what) {
  const std::string detail = error_stack_detail();
  H5Eclear2(H5E_DEFAULT);
  throw Error("cannot " + what + (detail.empty() ? std::string() : " (HDF5: " + detail + ")"));
}

}  // namespace blast::hdf5
