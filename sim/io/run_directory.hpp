// The run directory runs/<scene-name>/ and atomic file writes (temporary name, then rename), so
// an interrupted run never leaves a half-written file that a later tool would trust.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "scene/scene.hpp"

namespace blast {

/// Writes `content` to `path` through a temporary file in the same folder and a rename.
/// Throws std::runtime_error naming the file on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

class RunDirectory {
 public:
  /// Creates <root>/<scene.name>/ (root: the scene's output.directory unless `root_override` is
  /// non-empty) and proves it writable, before anything is simulated. Throws
  /// std::runtime_error with the path and the reason when it cannot.
  static RunDirectory prepare(const Scene& scene, const std::string& root_override = "");

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::filesystem::path file(std::string_view name) const { return path_ / name; }

  /// A fresh run replaces an earlier run's outputs in this folder (frames/, lineouts/, states/,
  /// probes.csv, log.txt, a resumed run's log.before-*.txt), so that frames or states of the old run, at steps the new one does
  /// not reach, are not mistaken for the new run's. Returns how many entries were removed.
  /// Never called when resuming.
  std::size_t remove_previous_outputs() const;
  /// Copies the scene that runs (scene.toml) and its fully resolved form (scene.resolved.toml).
  void write_scene(const Scene& scene) const;

 private:
  explicit RunDirectory(std::filesystem::path path) : path_(std::move(path)) {}
  std::filesystem::path path_;
};

}  // namespace blast
