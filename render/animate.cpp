// See animate.hpp. ffconcat: https://ffmpeg.org/ffmpeg-formats.html#concat-1 (the last file is
// listed twice: the concat demuxer ignores the duration of the final entry).
#include "render/animate.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <map>
#include <ostream>
#include <regex>
#include <set>

#include "render/atomic_file.hpp"

extern char** environ;

namespace blast::render {
namespace {

const std::regex k_frame_name(R"(([A-Za-z0-9_]+?)_([0-9]+)\.png)");

std::string quoted(const std::string& argument) {
  if (argument.find_first_of(" '\"\\$`*?[]()<>|;&") == std::string::npos) return argument;
  std::string q = "'";
  for (char c : argument) {
    if (c == '\'') {
      q += "'\\''";
    } else {
      q += c;
    }
  }
  q += '\'';
  return q;
}

}  // namespace

std::vector<std::string> frame_fields(const std::filesystem::path& run_directory) {
  std::set<std::string> fields;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(run_directory / "frames", error)) {
    std::smatch match;
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, match, k_frame_name)) fields.insert(match[1]);
  }
  return {fields.begin(), fields.end()};
}

std::vector<std::filesystem::path> frame_files(const std::filesystem::path& run_directory,
                                               const std::string& field) {
  std::map<long long, std::filesystem::path> by_step;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(run_directory / "frames", error)) {
    std::smatch match;
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, match, k_frame_name) && match[1] == field) {
      by_step[std::stoll(match[2])] = entry.path();
    }
  }
  std::vector<std::filesystem::path> files;
  for (auto& [step, path] : by_step) files.push_back(path);
  return files;
}

std::string ffconcat_list(const std::vector<std::filesystem::path>& frames,
                          double frames_per_second) {
  std::string list = "ffconcat version 1.0\n";
  char duration[64];
  std::snprintf(duration, sizeof duration, "duration %.6f\n", 1.0 / frames_per_second);
  for (const auto& f : frames) {
    list += "file '" + f.filename().string() + "'\n";
    list += duration;
  }
  if (!frames.empty()) list += "file '" + frames.back().filename().string() + "'\n";
  return list;
}

std::vector<std::string> ffmpeg_arguments(const AnimateOptions& options,
                                          const std::filesystem::path& list,
                                          const std::filesystem::path& output) {
  char rate[32];
  std::snprintf(rate, sizeof rate, "%g", options.frames_per_second);
  return {options.ffmpeg, "-hide_banner", "-loglevel", "error", "-y", "-f", "concat", "-i",
          list.string(),
          // H.264 wants even sizes and 4:2:0 for players to accept it.
          "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2,format=yuv420p", "-r", rate, "-movflags",
          "+faststart", output.string()};
}

int run_program(const std::vector<std::string>& arguments) {
  std::vector<char*> argv;
  for (const auto& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = ::posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ);
  if (spawned == ENOENT) return -1;
  if (spawned != 0) return -2;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -2;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -2;
}

int animate(const AnimateOptions& options, std::ostream& out, std::ostream& err) {
  const auto& run = options.run_directory;
  std::string field = options.field;
  if (field.empty()) {
    const auto fields = frame_fields(run);
    if (fields.empty()) {
      err << "error: no frames in " << (run / "frames").string()
          << "/ (a scene writes them with [render] frames = true)\n";
      return 1;
    }
    if (fields.size() > 1) {
      err << "error: frames of several fields in " << (run / "frames").string() << "/:";
      for (const auto& f : fields) err << " " << f;
      err << "; choose one with --field\n";
      return 1;
    }
    field = fields.front();
  }
  const auto frames = frame_files(run, field);
  if (frames.empty()) {
    err << "error: no " << field << "_<step>.png frames in " << (run / "frames").string() << "/\n";
    return 1;
  }
  const auto list = run / "frames" / (field + ".ffconcat");
  const auto output = options.output.empty() ? run / (field + ".mp4") : options.output;
  write_file_atomically(list, ffconcat_list(frames, options.frames_per_second));
  const auto arguments = ffmpeg_arguments(options, list, output);
  const int status = run_program(arguments);
  std::string command;
  for (const auto& a : arguments) {
    if (!command.empty()) command += ' ';
    command += quoted(a);
  }
  if (status == -1) {
    err << "error: '" << options.ffmpeg << "' was not found, so no video was made.\n"
        << "  Install ffmpeg (Debian/Ubuntu: apt-get install ffmpeg; Fedora: dnf install ffmpeg;"
           " macOS: brew install ffmpeg) and run this again, or run:\n    "
        << command << "\n  The " << frames.size() << " frames are in " << (run / "frames").string()
        << "/ and the frame list in " << list.string() << ".\n";
    return 4;
  }
  if (status != 0) {
    err << "error: ffmpeg failed (status " << status << "); the command was:\n    " << command
        << "\n";
    return 1;
  }
  out << "wrote " << output.string() << " (" << frames.size() << " frames of " << field << " at "
      << options.frames_per_second << " frames/s)\n";
  return 0;
}

}  // namespace blast::render
