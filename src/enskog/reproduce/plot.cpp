#include "enskog/reproduce/plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <iterator>
#include <map>
#include <string>
#include <string_view>

#include "enskog/core/error.hpp"
#include "enskog/serial/atomic_file.hpp"

namespace enskog::reproduce {

namespace {

// A colour-blind-safe palette (Okabe-Ito).
constexpr const char* palette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"};

std::string quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string plot_command(const Curve& c, int automatic_color) {
  constexpr int colors = static_cast<int>(std::size(palette));
  const int color = (c.color > 0 ? c.color - 1 : automatic_color) % colors;
  const std::string select = fmt::format("(strcol(1) eq {} ? ${} : 1/0)", quote(c.series), c.y_column);
  std::string using_part = fmt::format("using {}:{}", c.x_column, select);
  // Each style's gnuplot `with` ({} the colour), and whether it reads the error column.
  struct Style {
    const char* with;
    bool errors;
  };
  static const std::map<std::string, Style, std::less<>> styles = {
      {"lines", {"with lines lw 2 lc rgb '{}'", false}},
      {"points", {"with points pt 7 ps 0.8 lc rgb '{}'", false}},
      {"errorbars", {"with yerrorbars pt 7 ps 0.8 lc rgb '{}'", true}},
      {"dashed", {"with lines lw 2 dt 2 lc rgb '{}'", false}},
      {"linespoints", {"with linespoints lw 1.5 pt 7 ps 0.6 lc rgb '{}'", false}}};
  const auto style = styles.find(c.style.empty() ? std::string_view("lines") : std::string_view(c.style));
  if (style == styles.end())
    throw Error("curve style", "\"" + c.style + "\"", "must be lines, points, errorbars, dashed or linespoints");
  if (style->second.errors) using_part += fmt::format(":{}", c.error_column);
  const std::string with = fmt::format(fmt::runtime(style->second.with), palette[color]);
  const std::string title = c.title.empty() ? "notitle" : "title " + quote(c.title);
  return fmt::format("{} {} {} {}", quote(c.file), using_part, with, title);
}

}  // namespace

void LongTable::add(const std::string& series, const std::vector<double>& values) {
  std::string row = series;
  for (const double v : values) row += std::isfinite(v) ? fmt::format(",{:.10g}", v) : std::string(",");
  const auto it = std::find(series_.begin(), series_.end(), series);
  const auto index = static_cast<std::size_t>(it - series_.begin());
  if (it == series_.end()) series_.push_back(series);
  rows_.emplace_back(index, std::move(row));
}

void LongTable::write(const std::filesystem::path& path) const {
  // Each series' rows together (in order of first appearance), so that gnuplot draws
  // its lines unbroken by the rows of other series.
  auto rows = rows_;
  std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string text = "series";
  for (const auto& c : columns_) text += "," + c;
  text += "\n";
  for (const auto& r : rows) text += r.second + "\n";
  write_file_atomically(path, text);
}

std::string Figure::stem() const { return fmt::format("fig{:02}", number); }

std::string gnuplot_script(const Figure& figure) {
  const std::size_t n = figure.panels.size();
  const std::size_t cols = n <= 2 ? n : 2;
  const std::size_t rows = (n + cols - 1) / cols;
  const int width = static_cast<int>(cols) * 560;
  const int height = static_cast<int>(rows) * 420;
  std::string body;
  body += "set datafile separator ','\nset key noautotitle\nset grid lc rgb '#dddddd'\nset border lw 1.2\n";
  if (n > 1) body += fmt::format("set multiplot layout {},{}\n", rows, cols);
  for (const auto& p : figure.panels) {
    body += "reset\nset datafile separator ','\nset grid lc rgb '#dddddd'\n";
    body += fmt::format("set title {}\nset xlabel {}\nset ylabel {}\nset key {} spacing 1.1\n", quote(p.title),
                        quote(p.xlabel), quote(p.ylabel), p.key);
    body += p.log_x ? "set logscale x\nset format x '10^{%L}'\n" : "unset logscale x\n";
    body += p.log_y ? "set logscale y\nset format y '10^{%L}'\n" : "unset logscale y\n";
    if (!p.xrange.empty()) body += "set xrange " + p.xrange + "\n";
    if (!p.yrange.empty()) body += "set yrange " + p.yrange + "\n";
    body += "plot ";
    for (std::size_t k = 0; k < p.curves.size(); ++k) {
      body += (k == 0 ? "" : ", \\\n     ") + plot_command(p.curves[k], static_cast<int>(k));
    }
    body += "\n";
  }
  if (n > 1) body += "unset multiplot\n";
  const std::string stem = figure.stem();
  return fmt::format(
      "# {0}: written by enskog reproduce; run from the report directory: gnuplot gnuplot/{0}.gp\n"
      "set terminal pngcairo size {1},{2} font 'sans,10'\nset output '{0}.png'\n{3}"
      "set terminal svg size {1},{2} font 'sans,10' background rgb 'white'\nset output '{0}.svg'\n{3}"
      "unset output\n",
      stem, width, height, body);
}

void require_gnuplot() {
  if (std::system("gnuplot --version > /dev/null 2>&1") != 0) {
    throw Error("gnuplot is not installed (it draws the figures): run scripts/setup, or apt-get install gnuplot");
  }
}

void draw(const Figure& figure, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir / "gnuplot");
  const auto script = std::filesystem::path("gnuplot") / (figure.stem() + ".gp");
  write_file_atomically(dir / script, gnuplot_script(figure));
  const std::string log = (std::filesystem::path("gnuplot") / (figure.stem() + ".log")).string();
  const std::string command = "cd '" + dir.string() + "' && gnuplot " + script.string() + " > " + log + " 2>&1";
  if (std::system(command.c_str()) != 0) {
    throw Error("gnuplot failed on " + (dir / script).string() + " (see " + (dir / log).string() + ")");
  }
}

}  // namespace enskog::reproduce
