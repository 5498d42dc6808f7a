// See atomic_file.hpp.
#include "render/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

namespace blast::render {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

std::runtime_error file_error(const std::filesystem::path& path, const char* what) {
  return std::runtime_error("cannot " + std::string(what) + " " + path.string() + ": " +
                            std::strerror(errno));
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
  std::filesystem::path temporary = path;
  temporary += ".tmp-" + std::to_string(::getpid());
  {
    std::unique_ptr<std::FILE, FileCloser> file(std::fopen(temporary.c_str(), "wb"));
    if (!file) throw file_error(temporary, "create");
    if (std::fwrite(bytes.data(), 1, bytes.size(), file.get()) != bytes.size() ||
        std::fflush(file.get()) != 0) {
      const auto error = file_error(temporary, "write");
      file.reset();
      std::remove(temporary.c_str());
      throw error;
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const auto error = file_error(path, "rename a temporary file to");
    std::remove(temporary.c_str());
    throw error;
  }
}

}  // namespace blast::render
