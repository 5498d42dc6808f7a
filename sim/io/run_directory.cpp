// See run_directory.hpp.
#include "io/run_directory.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

#include "scene/scene_parser.hpp"

namespace blast {

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  std::filesystem::path temporary = path;
  temporary += ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw std::runtime_error("writing " + path.string() + " failed (disk full?)");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw std::runtime_error("cannot rename into " + path.string() + ": " + error.message());
  }
}

RunDirectory RunDirectory::prepare(const Scene& scene, const std::string& root_override) {
  const std::filesystem::path root = root_override.empty() ? scene.output.directory : root_override;
  const std::filesystem::path path = root / scene.name;
  std::error_code error;
  std::filesystem::create_directories(path, error);
  if (error) {
    throw std::runtime_error("cannot create the run directory " + path.string() + ": " +
                             error.message());
  }
  // Prove that files can be written there now, not after an hour of simulation.
  const std::filesystem::path probe = path / ".write-test";
  {
    std::ofstream out(probe);
    out << "ok\n";
    if (!out) {
      throw std::runtime_error("the run directory " + path.string() + " is not writable");
    }
  }
  std::filesystem::remove(probe, error);
  return RunDirectory(path);
}

std::size_t RunDirectory::remove_previous_outputs() const {
  std::size_t removed = 0;
  for (const char* name : {"frames", "lineouts", "states", "probes.csv", "log.txt"}) {
    std::error_code error;
    const std::uintmax_t count = std::filesystem::remove_all(path_ / name, error);
    if (error) {
      throw std::runtime_error("cannot remove the earlier run's " + (path_ / name).string() +
                               ": " + error.message());
    }
    removed += static_cast<std::size_t>(count);
  }
  // The logs a resumed run kept (log.before-<step>.txt).
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(path_, error)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with("log.before-") && name.ends_with(".txt")) {
      removed += std::filesystem::remove(entry.path(), error) ? 1 : 0;
    }
  }
  return removed;
}

void RunDirectory::write_scene(const Scene& scene) const {
  write_file_atomically(file("scene.toml"), scene.source_text);
  write_file_atomically(file("scene.resolved.toml"), resolved_scene_toml(scene));
}

}  // namespace blast
