// See font.hpp: the Font container, the font search and the choice of font.
#include "render/text/font.hpp"

#include <cstdlib>
#include <stdexcept>
#include <system_error>

namespace blast::render {

Font::Font(std::vector<Glyph> glyphs, int pixel_size, int ascender, int descender,
           std::string description)
    : glyphs_(std::move(glyphs)),
      pixel_size_(pixel_size),
      ascender_(ascender),
      descender_(descender),
      description_(std::move(description)) {
  if (glyphs_.size() != static_cast<std::size_t>(k_last - k_first + 1)) {
    throw std::logic_error("a font needs every printable ASCII glyph");
  }
}

const Glyph& Font::glyph(char c) const {
  if (c < k_first || c > k_last) c = '?';
  return glyphs_[static_cast<std::size_t>(c - k_first)];
}

std::filesystem::path find_dejavu_sans() {
  std::vector<std::filesystem::path> candidates;
  if (const char* chosen = std::getenv("BLAST_FONT"); chosen && *chosen) {
    candidates.emplace_back(chosen);
  }
  for (const char* p : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",    // Debian, Ubuntu
                        "/usr/share/fonts/dejavu-sans-fonts/DejaVuSans.ttf",  // Fedora
                        "/usr/share/fonts/dejavu/DejaVuSans.ttf",
                        "/usr/share/fonts/TTF/DejaVuSans.ttf",  // Arch
                        "/usr/local/share/fonts/DejaVuSans.ttf"}) {
    candidates.emplace_back(p);
  }
  for (const auto& path : candidates) {
    std::error_code error;
    if (std::filesystem::is_regular_file(path, error)) return path;
  }
  return {};
}

Font open_font(int pixel_size) {
  const std::filesystem::path path = find_dejavu_sans();
  if (!path.empty()) {
    try {
      return freetype_font(path, pixel_size);
    } catch (const std::exception&) {
      // An unreadable or broken font file: the embedded font still gives legible text.
    }
  }
  return embedded_font(pixel_size);
}

}  // namespace blast::render
