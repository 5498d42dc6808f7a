// Writing a whole file atomically: the bytes go to a temporary name in the same folder, which is
// then renamed over the target, so that an interrupted run never leaves a half-written PNG or
// CSV that a later tool (animate, replay) would trust. (The same rule as sim/io's writer; the
// renderer does not depend on sim/io.)
#pragma once

#include <filesystem>
#include <string_view>

namespace blast::render {

/// Throws std::runtime_error naming the file and the reason.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace blast::render
