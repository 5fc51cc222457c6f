#pragma once
// Reading the reference data of ../shared/refdata: CSV files whose '#' lines are comments.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace flightsim::test {

std::filesystem::path refdata_dir();   // ../shared/refdata
std::filesystem::path data_dir();      // the project's data/
std::filesystem::path test_data_dir(); // tests/data

/// A CSV table: a header row of column names, then rows of numbers (or text).
class CsvTable {
 public:
  /// Reads a file; skips lines starting with '#'. Fails the test (throws) if unreadable.
  static CsvTable read(const std::filesystem::path& file);

  std::size_t rows() const { return cells_.size(); }
  bool has(const std::string& column) const { return index_.count(column) != 0; }
  /// The number in a cell; throws std::out_of_range for an unknown column.
  double number(std::size_t row, const std::string& column) const;
  const std::string& text(std::size_t row, const std::string& column) const;
  const std::vector<std::string>& columns() const { return names_; }

 private:
  std::vector<std::string> names_;
  std::map<std::string, std::size_t> index_;
  std::vector<std::vector<std::string>> cells_;
};

}  // namespace flightsim::test
