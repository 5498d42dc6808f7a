// libFuzzer target: the scene parser and validator (fuzz_entries.hpp, scene_input).
#include <cstddef>
#include <cstdint>

#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)blast::fuzz::scene_input({data, size});
  return 0;
}
