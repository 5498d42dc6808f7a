// `blast animate RUN_DIR`: the frames of one field, in step order, made into an MP4 by ffmpeg.
// ffmpeg is started with an argument vector (posix_spawnp, no shell, so no quoting issues with
// run paths); its input is an ffconcat list written next to the frames, which keeps the step
// order whatever the step numbers are. Without ffmpeg it says how to get it and prints the
// command to run.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace blast::render {

struct AnimateOptions {
  std::filesystem::path run_directory;
  std::string field;  ///< empty: the only field with frames
  double frames_per_second = 10.0;
  std::filesystem::path output;   ///< empty: <run>/<field>.mp4
  std::string ffmpeg = "ffmpeg";  ///< program name (looked up on PATH) or path
};

/// The fields with frames in <run>/frames (from the names <field>_<step>.png), sorted.
[[nodiscard]] std::vector<std::string> frame_fields(const std::filesystem::path& run_directory);

/// The frames of `field`, sorted by step number.
[[nodiscard]] std::vector<std::filesystem::path> frame_files(
    const std::filesystem::path& run_directory, const std::string& field);

/// The ffconcat list text for these frames (names relative to the frames folder).
[[nodiscard]] std::string ffconcat_list(const std::vector<std::filesystem::path>& frames,
                                        double frames_per_second);

/// ffmpeg's argument vector (argv[0] included).
[[nodiscard]] std::vector<std::string> ffmpeg_arguments(const AnimateOptions& options,
                                                        const std::filesystem::path& list,
                                                        const std::filesystem::path& output);

/// Runs `arguments` (argv[0] searched on PATH) and waits. Returns the exit status; -1 when the
/// program does not exist (ENOENT), -2 when it could not be started or was killed.
int run_program(const std::vector<std::string>& arguments);

/// The whole command; messages to `out` and `err`. Returns a process exit code: 0 done,
/// 1 no frames or ffmpeg failed, 4 ffmpeg missing.
int animate(const AnimateOptions& options, std::ostream& out, std::ostream& err);

}  // namespace blast::render
