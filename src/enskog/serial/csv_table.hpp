// A numeric CSV file with a header line, read into columns by name (timeseries.csv,
// velocity_histograms.csv, results.csv of our own runs). Non-numeric cells read as NaN.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace enskog {

class CsvTable {
 public:
  // Throws enskog::Error if the file cannot be read or has no header.
  explicit CsvTable(const std::filesystem::path& path);

  [[nodiscard]] bool has(const std::string& name) const { return columns_.contains(name); }
  // The column names in the order of the header line.
  [[nodiscard]] const std::vector<std::string>& names() const { return names_; }
  // Throws enskog::Error naming the file and the column if it is absent.
  [[nodiscard]] const std::vector<double>& column(const std::string& name) const;
  [[nodiscard]] std::size_t rows() const { return rows_; }

 private:
  std::filesystem::path path_;
  std::vector<std::string> names_;
  std::map<std::string, std::vector<double>> columns_;
  std::size_t rows_ = 0;
};

}  // namespace enskog
