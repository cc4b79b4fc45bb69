#include "enskog/serial/csv_table.hpp"

#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "enskog/core/error.hpp"

namespace enskog {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

double to_number(const std::string& cell) {
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (cell.empty() || end != cell.c_str() + cell.size()) return std::numeric_limits<double>::quiet_NaN();
  return v;
}

}  // namespace

CsvTable::CsvTable(const std::filesystem::path& path) : path_(path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read '" + path.string() + "'");
  std::string line;
  if (!std::getline(in, line)) throw Error("'" + path.string() + "' is empty (no header line)");
  names_ = split(line);
  std::vector<std::vector<double>*> targets;
  for (const auto& n : names_) targets.push_back(&columns_[n]);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto cells = split(line);
    for (std::size_t k = 0; k < targets.size(); ++k) {
      targets[k]->push_back(k < cells.size() ? to_number(cells[k]) : std::numeric_limits<double>::quiet_NaN());
    }
    ++rows_;
  }
}

const std::vector<double>& CsvTable::column(const std::string& name) const {
  const auto it = columns_.find(name);
  if (it == columns_.end()) throw Error("'" + path_.string() + "' has no column '" + name + "'");
  return it->second;
}

}  // namespace enskog
