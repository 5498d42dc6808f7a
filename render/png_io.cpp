// See png_io.hpp. libpng reports errors by longjmp to the setjmp point of the caller; the
// functions that call setjmp (encode_rows, decode_rows) hold no C++ objects with destructors,
// and every owning object (the png structs, the FILE, the buffers) lives in their callers, so a
// longjmp never skips a destructor. The failure is turned into an exception afterwards.
#include "render/png_io.hpp"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "render/atomic_file.hpp"

namespace blast::render {
namespace {

/// Error text and output buffer shared with the libpng callbacks.
struct PngSession {
  char message[256] = "unknown libpng error";
  std::string* output = nullptr;
  bool out_of_memory = false;
};

void on_error(png_structp png, png_const_charp message) {
  auto* session = static_cast<PngSession*>(png_get_error_ptr(png));
  std::snprintf(session->message, sizeof session->message, "%s", message);
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

void on_write(png_structp png, png_bytep data, png_size_t length) {
  auto* session = static_cast<PngSession*>(png_get_io_ptr(png));
  try {
    session->output->append(reinterpret_cast<const char*>(data), length);
  } catch (...) {
    session->out_of_memory = true;
  }
  if (session->out_of_memory) png_error(png, "out of memory while encoding");
}

void on_flush(png_structp) {}

/// Owns a write struct and its info struct.
class PngWriter {
 public:
  explicit PngWriter(PngSession& session)
      : png_(png_create_write_struct(PNG_LIBPNG_VER_STRING, &session, on_error, on_warning)) {
    if (png_) info_ = png_create_info_struct(png_);
    if (!png_ || !info_) throw std::runtime_error("libpng: cannot create a write struct");
  }
  ~PngWriter() { png_destroy_write_struct(&png_, &info_); }
  PngWriter(const PngWriter&) = delete;
  PngWriter& operator=(const PngWriter&) = delete;
  png_structp png() const { return png_; }
  png_infop info() const { return info_; }

 private:
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
};

class PngReader {
 public:
  explicit PngReader(PngSession& session)
      : png_(png_create_read_struct(PNG_LIBPNG_VER_STRING, &session, on_error, on_warning)) {
    if (png_) info_ = png_create_info_struct(png_);
    if (!png_ || !info_) throw std::runtime_error("libpng: cannot create a read struct");
  }
  ~PngReader() { png_destroy_read_struct(&png_, &info_, nullptr); }
  PngReader(const PngReader&) = delete;
  PngReader& operator=(const PngReader&) = delete;
  png_structp png() const { return png_; }
  png_infop info() const { return info_; }

 private:
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
};

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

bool is_opaque(const Image& image) {
  const std::uint8_t* p = image.data();
  for (std::size_t k = 3; k < image.byte_size(); k += 4) {
    if (p[k] != 255) return false;
  }
  return true;
}

/// The setjmp frame of encoding: no objects with destructors here.
bool encode_rows(png_structp png, png_infop info, const Image& image, int level, bool opaque,
                 png_text* texts, int text_count, png_bytep* rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, png_get_error_ptr(png), on_write, on_flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width()),
               static_cast<png_uint_32>(image.height()), 8,
               opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, level);
  // Smooth colour-mapped fields compress well with the cheap "up" filter; adaptive filtering
  // costs more time than it saves bytes at the fast levels.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, level <= 3 ? PNG_FILTER_UP : PNG_ALL_FILTERS);
  if (text_count > 0) png_set_text(png, info, texts, text_count);
  png_write_info(png, info);
  if (opaque) png_set_filler(png, 0, PNG_FILLER_AFTER);  // drop the alpha byte of RGBA rows
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

/// The setjmp frame of decoding: reads the header and text, then (when `rows` is set) pixels.
bool decode_header(png_structp png, png_infop info, std::FILE* file) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_read_info(png, info);
  png_set_expand(png);  // palette -> RGB, grey < 8 bits -> 8 bits, tRNS -> alpha
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  return true;
}

bool decode_rows(png_structp png, png_infop info, png_bytep* rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, info);
  return true;
}

}  // namespace

std::string encode_png(const Image& image, const PngOptions& options) {
  if (options.compression < 0 || options.compression > 9) {
    throw std::invalid_argument("PNG compression level must be 0..9");
  }
  std::string output;
  output.reserve(image.byte_size() / 4);
  PngSession session;
  session.output = &output;
  PngWriter writer(session);

  std::vector<png_text> texts(options.text.size());
  for (std::size_t k = 0; k < texts.size(); ++k) {
    const PngText& t = options.text[k];
    if (t.key.empty() || t.key.size() > 79) {
      throw std::invalid_argument("PNG text key must have 1..79 characters: '" + t.key + "'");
    }
    std::memset(&texts[k], 0, sizeof texts[k]);
    texts[k].compression =
        t.value.size() > 512 ? PNG_ITXT_COMPRESSION_zTXt : PNG_ITXT_COMPRESSION_NONE;
    texts[k].key = const_cast<char*>(t.key.c_str());
    texts[k].text = const_cast<char*>(t.value.c_str());
    texts[k].itxt_length = t.value.size();
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height()));
  for (int y = 0; y < image.height(); ++y) {
    rows[y] = const_cast<png_bytep>(image.data() + static_cast<std::size_t>(y) * image.width() * 4);
  }
  if (!encode_rows(writer.png(), writer.info(), image, options.compression, is_opaque(image),
                   texts.data(), static_cast<int>(texts.size()), rows.data())) {
    throw std::runtime_error(std::string("libpng: ") + session.message);
  }
  return output;
}

void write_png(const std::filesystem::path& path, const Image& image, const PngOptions& options) {
  write_file_atomically(path, encode_png(image, options));
}

const std::string* PngFile::find_text(const std::string& key) const {
  for (const auto& t : text) {
    if (t.key == key) return &t.value;
  }
  return nullptr;
}

PngFile read_png(const std::filesystem::path& path) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw std::runtime_error("cannot open " + path.string());
  PngSession session;
  PngReader reader(session);
  auto fail = [&] { return std::runtime_error(path.string() + ": libpng: " + session.message); };
  if (!decode_header(reader.png(), reader.info(), file.get())) throw fail();
  const auto width = static_cast<int>(png_get_image_width(reader.png(), reader.info()));
  const auto height = static_cast<int>(png_get_image_height(reader.png(), reader.info()));
  if (png_get_rowbytes(reader.png(), reader.info()) != static_cast<std::size_t>(width) * 4) {
    throw std::runtime_error(path.string() + ": unexpected row layout after conversion to RGBA");
  }
  PngFile result{Image(width, height), {}};
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    rows[y] = result.image.data() + static_cast<std::size_t>(y) * width * 4;
  }
  if (!decode_rows(reader.png(), reader.info(), rows.data())) throw fail();
  png_textp texts = nullptr;
  const int count = png_get_text(reader.png(), reader.info(), &texts, nullptr);
  for (int k = 0; k < count; ++k) {
    const std::size_t length = texts[k].compression >= PNG_ITXT_COMPRESSION_NONE
                                   ? texts[k].itxt_length
                                   : texts[k].text_length;
    result.text.push_back({texts[k].key, std::string(texts[k].text, length)});
  }
  return result;
}

}  // namespace blast::render
