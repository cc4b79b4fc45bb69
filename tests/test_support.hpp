// Shared helpers of the test suites: reading the reference tables in reference/ and
// building small systems by hand.
#pragma once

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace enskog::testing {

// The whole content of a file ("" if it cannot be read).
inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A CSV reference table: column name -> values.
class ReferenceTable {
 public:
  explicit ReferenceTable(const std::string& file) {
    const std::string path = std::string(ENSKOG_REFERENCE_DIR) + "/" + file;
    std::ifstream in(path);
    if (!in) throw std::runtime_error("missing reference table " + path);
    std::string line;
    std::getline(in, line);
    strip_cr(line);
    std::stringstream header(line);
    for (std::string name; std::getline(header, name, ',');) names_.push_back(name);
    while (std::getline(in, line)) {
      strip_cr(line);
      if (line.empty()) continue;
      std::stringstream row(line);
      std::size_t k = 0;
      for (std::string cell; std::getline(row, cell, ',') && k < names_.size(); ++k) {
        columns_[names_[k]].push_back(std::stod(cell));
      }
    }
  }
  [[nodiscard]] const std::vector<double>& column(const std::string& name) const { return columns_.at(name); }
  // The value of column `name` in the row where column `key` equals `at` (to 1e-9).
  [[nodiscard]] double lookup(const std::string& key, double at, const std::string& name) const {
    const auto& keys = column(key);
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (std::abs(keys[i] - at) < 1e-9) return column(name)[i];
    }
    throw std::runtime_error("no row " + key + " = " + std::to_string(at));
  }
  // The same with two key columns.
  [[nodiscard]] double lookup(const std::string& k1, double a1, const std::string& k2, double a2,
                              const std::string& name) const {
    const auto& c1 = column(k1);
    const auto& c2 = column(k2);
    for (std::size_t i = 0; i < c1.size(); ++i) {
      if (std::abs(c1[i] - a1) < 1e-9 && std::abs(c2[i] - a2) < 1e-9) return column(name)[i];
    }
    throw std::runtime_error("no row");
  }

 private:
  static void strip_cr(std::string& line) {
    if (!line.empty() && line.back() == '\r') line.pop_back();  // some tables have CRLF endings
  }
  std::vector<std::string> names_;
  std::map<std::string, std::vector<double>> columns_;
};

}  // namespace enskog::testing
