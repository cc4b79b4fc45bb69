// Figures as data: long-format CSV tables (one column names the series) and a small
// description of panels and curves, turned into a gnuplot script that writes the PNG
// and the SVG. Every number plotted is in the CSV beside the figure.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace enskog::reproduce {

// Rows of a long-format table: the series name, then numbers.
class LongTable {
 public:
  explicit LongTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}
  void add(const std::string& series, const std::vector<double>& values);
  // Writes the table atomically (header: series,<columns>).
  void write(const std::filesystem::path& path) const;
  [[nodiscard]] bool empty() const { return rows_.empty(); }

 private:
  std::vector<std::string> columns_;
  std::vector<std::string> series_;
  std::vector<std::pair<std::size_t, std::string>> rows_;  // (series index, text)
};

struct Curve {
  std::string file;    // relative to the report directory, e.g. data/fig03.csv
  std::string series;  // the value of the series column to plot
  std::string title;   // legend; empty: none
  std::string style;   // "points", "errorbars" (x, y, y_err), "lines" (or empty), "dashed", "linespoints"
  int x_column = 2;    // 1-based gnuplot columns: series is 1
  int y_column = 3;
  int error_column = 4;
  int color = 0;  // index into the palette, 0: automatic
};

struct Panel {
  std::string title;
  std::string xlabel;
  std::string ylabel;
  bool log_x = false;
  bool log_y = false;
  std::string xrange;  // gnuplot syntax "[0:0.65]", empty: auto
  std::string yrange;
  std::string key = "top left";
  std::vector<Curve> curves;
};

struct Figure {
  int number = 0;
  std::vector<Panel> panels;               // side by side (more than 2: a 2-column grid)
  [[nodiscard]] std::string stem() const;  // "fig03"
};

// The gnuplot script that draws the figure into <stem>.png and <stem>.svg.
std::string gnuplot_script(const Figure& figure);
// Writes gnuplot/<stem>.gp under dir and runs gnuplot in dir; throws enskog::Error if it fails.
void draw(const Figure& figure, const std::filesystem::path& dir);
// Throws enskog::Error with the remedy when gnuplot is not installed.
void require_gnuplot();

}  // namespace enskog::reproduce
