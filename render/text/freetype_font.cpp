// freetype_font(): rasterises printable ASCII with FreeType 2 (FT_Load_Char with
// FT_LOAD_RENDER, 8-bit anti-aliased coverage). Mind: bitmap rows are `pitch` bytes apart
// (pitch may exceed the width, and is negative for bottom-up bitmaps); advances and metrics are
// 26.6 fixed point. FreeType API reference: https://freetype.org/freetype2/docs/reference/
#include <ft2build.h>
#include FT_FREETYPE_H

#include <memory>
#include <stdexcept>
#include <string>

#include "render/text/font.hpp"

namespace blast::render {
namespace {

struct LibraryDeleter {
  void operator()(FT_Library library) const { FT_Done_FreeType(library); }
};
struct FaceDeleter {
  void operator()(FT_Face face) const { FT_Done_Face(face); }
};
using LibraryHandle = std::unique_ptr<std::remove_pointer_t<FT_Library>, LibraryDeleter>;
using FaceHandle = std::unique_ptr<std::remove_pointer_t<FT_Face>, FaceDeleter>;

int from_26_6(FT_Pos v) {
  return static_cast<int>((v + 32) >> 6);
}

Glyph copy_glyph(FT_GlyphSlot slot) {
  const FT_Bitmap& bitmap = slot->bitmap;
  if (bitmap.pixel_mode != FT_PIXEL_MODE_GRAY && bitmap.rows > 0) {
    throw std::runtime_error("FreeType gave a glyph that is not 8-bit grey");
  }
  Glyph g;
  g.width = static_cast<int>(bitmap.width);
  g.height = static_cast<int>(bitmap.rows);
  g.left = slot->bitmap_left;
  g.top = slot->bitmap_top;
  g.advance = from_26_6(slot->advance.x);
  g.coverage.resize(static_cast<std::size_t>(g.width) * g.height);
  for (int row = 0; row < g.height; ++row) {
    // With a negative pitch the first row in memory is the bottom one.
    const int source_row = bitmap.pitch >= 0 ? row : g.height - 1 - row;
    const unsigned char* src =
        bitmap.buffer + static_cast<std::ptrdiff_t>(source_row) * std::abs(bitmap.pitch);
    std::copy(src, src + g.width, g.coverage.begin() + static_cast<std::ptrdiff_t>(row) * g.width);
  }
  return g;
}

}  // namespace

Font freetype_font(const std::filesystem::path& path, int pixel_size) {
  FT_Library raw_library = nullptr;
  if (FT_Init_FreeType(&raw_library) != 0) throw std::runtime_error("FreeType: cannot start");
  LibraryHandle library(raw_library);
  FT_Face raw_face = nullptr;
  if (FT_New_Face(library.get(), path.c_str(), 0, &raw_face) != 0) {
    throw std::runtime_error("FreeType: cannot open the font " + path.string());
  }
  FaceHandle face(raw_face);
  if (FT_Set_Pixel_Sizes(face.get(), 0, static_cast<FT_UInt>(pixel_size)) != 0) {
    throw std::runtime_error("FreeType: cannot size " + path.string());
  }
  std::vector<Glyph> glyphs;
  for (char c = Font::k_first; c <= Font::k_last; ++c) {
    if (FT_Load_Char(face.get(), static_cast<FT_ULong>(c), FT_LOAD_RENDER) != 0) {
      throw std::runtime_error(std::string("FreeType: cannot render '") + c + "'");
    }
    glyphs.push_back(copy_glyph(face->glyph));
  }
  const FT_Size_Metrics& m = face->size->metrics;
  std::string description = std::string(face->family_name ? face->family_name : "?") + " " +
                            std::to_string(pixel_size) + " px (" + path.string() + ")";
  return Font(std::move(glyphs), pixel_size, from_26_6(m.ascender), -from_26_6(m.descender),
              std::move(description));
}

}  // namespace blast::render
