// libFuzzer target: the HDF5 state reader (fuzz_entries.hpp, state_input).
#include <cstddef>
#include <cstdint>

#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)blast::fuzz::state_input({data, size});
  return 0;
}

extern "C" const char* __lsan_default_suppressions() { return blast::fuzz::k_lsan_suppressions; }
