// PNG files through libpng: encoding an Image with text chunks (scene, time, step, field, range,
// code version: the provenance a user asks for in every picture), and reading one back with its
// text (for tests and tools). PNG spec: https://www.w3.org/TR/png/ (sec. 11.3.3 text chunks).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "render/image.hpp"

namespace blast::render {

/// One text chunk. Keys are 1-79 Latin-1 characters (PNG sec. 11.3.3); values are UTF-8 (iTXt),
/// compressed when long.
struct PngText {
  std::string key;
  std::string value;
  friend bool operator==(const PngText&, const PngText&) = default;
};

struct PngOptions {
  int compression = 1;  ///< zlib level 0..9
  std::vector<PngText> text;
};

/// The PNG bytes of `image` (RGB if it is opaque, else RGBA). Throws std::runtime_error.
[[nodiscard]] std::string encode_png(const Image& image, const PngOptions& options);

/// encode_png, then an atomic write to `path`.
void write_png(const std::filesystem::path& path, const Image& image, const PngOptions& options);

struct PngFile {
  Image image;  ///< always RGBA
  std::vector<PngText> text;
  /// The value of text chunk `key`, or nullptr.
  [[nodiscard]] const std::string* find_text(const std::string& key) const;
};

/// Reads any 8-bit or 16-bit PNG as RGBA. Throws std::runtime_error naming the file.
[[nodiscard]] PngFile read_png(const std::filesystem::path& path);

}  // namespace blast::render
