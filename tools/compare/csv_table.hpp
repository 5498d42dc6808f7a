// A small reader for the project's own CSV files (probes.csv, the compare report's tables): a
// header row and plain numeric or text fields (no quoted commas), as the writers produce them.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace blast::tools {

struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  /// The column's index; throws std::runtime_error naming the column when absent.
  [[nodiscard]] std::size_t column(const std::string& name) const;
  /// The column as numbers (empty fields: NaN).
  [[nodiscard]] std::vector<double> numbers(const std::string& name) const;
};

/// Throws std::runtime_error naming the file when it cannot be read or has no header.
[[nodiscard]] CsvTable read_csv_table(const std::filesystem::path& path);

}  // namespace blast::tools
