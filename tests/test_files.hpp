// Scratch folders and file reading for the tests that write runs to disk (tests/io, tests/tools).
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace blast::test {

namespace fs = std::filesystem;

/// A fresh empty folder under the system's temporary folder, named for the test and the process
/// id, so that tests run side by side (ctest -j, two build trees) never share one.
inline fs::path fresh_directory(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("blast-test-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// The whole text of the file at `path` (empty if it cannot be read).
inline std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// One CSV row, fields keyed by the header's names.
using CsvRow = std::map<std::string, std::string>;

/// The rows of a CSV file the project wrote (a header line, no quoted commas), keyed by the
/// header; `columns`, if given, gets the header in order. A row with another number of fields
/// than the header throws.
inline std::vector<CsvRow> read_csv(const fs::path& path,
                                    std::vector<std::string>* columns = nullptr) {
  std::istringstream in(read(path));
  const auto split = [](const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    std::string f;
    while (std::getline(s, f, ',')) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    return fields;
  };
  std::string line;
  std::getline(in, line);
  const auto header = split(line);
  if (columns) *columns = header;
  std::vector<CsvRow> rows;
  while (std::getline(in, line)) {
    const auto fields = split(line);
    if (fields.size() != header.size()) {
      throw std::runtime_error(path.string() + ": a row of " + std::to_string(fields.size()) +
                               " fields under a header of " + std::to_string(header.size()));
    }
    CsvRow row;
    for (std::size_t k = 0; k < header.size(); ++k) row[header[k]] = fields[k];
    rows.push_back(row);
  }
  return rows;
}

}  // namespace blast::test
