// The entry points of the fuzz targets (libFuzzer, clang) and of the corpus replay test (any
// compiler): each takes one input's bytes and exercises a reader as the tools use it. A rejected
// input must end in the project's own error type, which these swallow; anything else (a crash,
// undefined behaviour, another exception, a broken invariant of an accepted input) escapes as
// the fuzzer's finding or the replay test's failure.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace blast::fuzz {

/// The scene parser: the bytes as TOML text named "fuzz.toml" through parse_scene(), the entry
/// load_scene() reads files with. SceneError is the expected rejection. An accepted scene must
/// also survive resolved_scene_toml() and parse back (the resolved text is a valid scene).
/// Returns whether the scene was accepted.
bool scene_input(std::span<const std::uint8_t> bytes);

/// The HDF5 state reader: the bytes written to a scratch file (one per process) and read with
/// read_state_header() and read_state_file(), the readers of `blast inspect`, restart and
/// replay. StateFileError is the expected rejection. An accepted state must have arrays of the
/// sizes its header states and must load into a SavedState (what `blast replay` draws); no
/// HDF5 identifier may stay open, whatever the outcome.
/// Returns whether the state was accepted.
bool state_input(std::span<const std::uint8_t> bytes);

/// LeakSanitizer suppressions for the programs that run these entries: HDF5 1.10.8 leaks
/// metadata-cache entries it fails to load from a corrupted file (H5C_protect after a failed
/// checksum or decode; found by fuzz_state, stack entirely inside libhdf5). Not ours to fix;
/// our own handles are checked by state_input() instead.
inline constexpr const char* k_lsan_suppressions = "leak:libhdf5_serial.so\nleak:libhdf5.so\n";

}  // namespace blast::fuzz
