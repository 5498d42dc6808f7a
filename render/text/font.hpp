// A font as the renderer uses it: the printable ASCII glyphs rasterised once at one pixel size
// (coverage bitmaps, top-down rows) with their metrics. open_font() finds DejaVu Sans at run
// time and rasterises it with FreeType; without a font file (or FreeType failing) it falls back
// to an embedded public-domain 8x8 bitmap font, so text never depends on the machine.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace blast::render {

struct Glyph {
  int width = 0, height = 0;           ///< of the coverage bitmap
  int left = 0;                        ///< from the pen position to the bitmap's left column
  int top = 0;                         ///< from the baseline up to the bitmap's top row
  int advance = 0;                     ///< pen advance in pixels
  std::vector<std::uint8_t> coverage;  ///< width * height, row 0 at the top
};

class Font {
 public:
  static constexpr char k_first = ' ', k_last = '~';

  Font(std::vector<Glyph> glyphs, int pixel_size, int ascender, int descender,
       std::string description);

  /// The glyph of `c`; characters outside printable ASCII are drawn as '?'.
  [[nodiscard]] const Glyph& glyph(char c) const;
  [[nodiscard]] int pixel_size() const { return pixel_size_; }
  [[nodiscard]] int ascender() const { return ascender_; }    ///< above the baseline
  [[nodiscard]] int descender() const { return descender_; }  ///< below the baseline, >= 0
  [[nodiscard]] int line_height() const { return ascender_ + descender_; }
  /// "DejaVu Sans 16 px (/usr/share/...)" or "embedded 8x8 bitmap font, 16 px"
  [[nodiscard]] const std::string& description() const { return description_; }

 private:
  std::vector<Glyph> glyphs_;  // k_first .. k_last
  int pixel_size_, ascender_, descender_;
  std::string description_;
};

/// The embedded bitmap font scaled by a whole factor to about `pixel_size`.
[[nodiscard]] Font embedded_font(int pixel_size);

/// The TrueType font at `path` at `pixel_size` through FreeType. Throws std::runtime_error.
[[nodiscard]] Font freetype_font(const std::filesystem::path& path, int pixel_size);

/// DejaVuSans.ttf: $BLAST_FONT if set, else the usual Debian, Fedora and Arch locations; empty
/// if none exists.
[[nodiscard]] std::filesystem::path find_dejavu_sans();

/// freetype_font(find_dejavu_sans()) or, failing that, embedded_font().
[[nodiscard]] Font open_font(int pixel_size);

}  // namespace blast::render
