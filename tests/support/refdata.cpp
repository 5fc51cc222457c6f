#include "support/refdata.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace flightsim::test {

std::filesystem::path refdata_dir() { return FLIGHTSIM_REFDATA_DIR; }
std::filesystem::path data_dir() { return FLIGHTSIM_DATA_DIR; }
std::filesystem::path test_data_dir() { return FLIGHTSIM_TEST_DATA_DIR; }

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    out.push_back(cell);
  }
  return out;
}
}  // namespace

CsvTable CsvTable::read(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read reference file " + file.string());
  CsvTable t;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (t.names_.empty()) {
      t.names_ = split(line);
      for (std::size_t i = 0; i < t.names_.size(); ++i) t.index_.emplace(t.names_[i], i);
    } else {
      t.cells_.push_back(split(line));
    }
  }
  return t;
}

const std::string& CsvTable::text(std::size_t row, const std::string& column) const {
  const auto it = index_.find(column);
  if (it == index_.end()) throw std::out_of_range("no column " + column);
  return cells_.at(row).at(it->second);
}

double CsvTable::number(std::size_t row, const std::string& column) const {
  return std::stod(text(row, column));
}

}  // namespace flightsim::test
