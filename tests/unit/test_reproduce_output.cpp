// The pieces of `enskog reproduce` that do not simulate: long-format tables keep each
// series together, the gnuplot script selects series by name and writes PNG and SVG,
// and the report carries every finding with its verdict into report.md and report.html.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../test_support.hpp"
#include "enskog/core/error.hpp"
#include "enskog/reproduce/plot.hpp"
#include "enskog/reproduce/report.hpp"

namespace {

namespace fs = std::filesystem;
using namespace enskog::reproduce;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ReproduceOutput, LongTableKeepsEachSeriesTogether) {
  const fs::path file = enskog::testing::scratch_root() / "enskog_long_table.csv";
  LongTable t({"x", "y"});
  t.add("a", {1.0, 2.0});
  t.add("b", {1.0, 3.0});
  t.add("a", {2.0, 4.5});
  t.add("b", {2.0, std::numeric_limits<double>::quiet_NaN()});
  t.write(file);
  EXPECT_EQ(read(file), "series,x,y\na,1,2\na,2,4.5\nb,1,3\nb,2,\n");
}

TEST(ReproduceOutput, GnuplotScriptSelectsSeriesAndWritesBothFormats) {
  Figure f;
  f.number = 7;
  Panel p;
  p.title = "it's a test";
  p.curves.push_back(Curve{"data/fig07.csv", "soft", "soft spheres", "errorbars", 2, 3, 4, 1});
  p.curves.push_back(Curve{"data/fig07.csv", "hard", "", "lines", 2, 3, 4, 2});
  f.panels = {p, p};
  const std::string script = gnuplot_script(f);
  EXPECT_NE(script.find("set output 'fig07.png'"), std::string::npos);
  EXPECT_NE(script.find("set output 'fig07.svg'"), std::string::npos);
  EXPECT_NE(script.find("(strcol(1) eq 'soft' ? $3 : 1/0):4 with yerrorbars"), std::string::npos) << script;
  EXPECT_NE(script.find("(strcol(1) eq 'hard' ? $3 : 1/0) with lines"), std::string::npos) << script;
  EXPECT_NE(script.find("set title 'it''s a test'"), std::string::npos) << script;  // quotes escaped
  EXPECT_NE(script.find("set multiplot layout 1,2"), std::string::npos) << script;
}

TEST(ReproduceOutput, AnUnknownCurveStyleIsRefusedNotDrawnAsLines) {
  Figure f;
  f.number = 7;
  Panel p;
  p.curves.push_back(Curve{"data/fig07.csv", "soft", "", "errorbar", 2, 3, 4, 1});
  f.panels = {p};
  try {
    (void)gnuplot_script(f);
    FAIL() << "a typo in a curve style was drawn";
  } catch (const enskog::Error& e) {
    EXPECT_NE(std::string(e.what()).find("curve style"), std::string::npos) << e.what();
  }
}

TEST(ReproduceOutput, GnuplotDrawsTheFigure) {
  const fs::path dir = enskog::testing::scratch_root() / "enskog_draw_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "data");
  LongTable t({"x", "y", "err"});
  for (int k = 0; k < 5; ++k) t.add("s", {0.1 * k, k * k * 1.0, 0.1});
  t.write(dir / "data" / "fig01.csv");
  Figure f;
  f.number = 1;
  Panel p;
  p.curves.push_back(Curve{"data/fig01.csv", "s", "s", "errorbars", 2, 3, 4, 0});
  f.panels = {p};
  require_gnuplot();
  draw(f, dir);
  EXPECT_GT(fs::file_size(dir / "fig01.png"), 1000U);
  EXPECT_NE(read(dir / "fig01.svg").find("<svg"), std::string::npos);
}

TEST(ReproduceOutput, ReportListsEveryFindingWithItsVerdict) {
  const fs::path dir = enskog::testing::scratch_root() / "enskog_report_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "fig03.svg") << "<?xml version=\"1.0\"?>\n<svg id=\"inlined\"></svg>\n";
  FigureReport f;
  f.number = 3;
  f.title = "y against phi";
  f.conditions = "e = 1";
  f.findings = {{"claim | one", "y = 2.97 < 3", Verdict::reproduced},
                {"claim two", "off by 5 %", Verdict::not_reproduced}};
  ReportHeader h;
  h.command = "enskog reproduce ye2005 --quick";
  write_report(dir, h, {f});
  const std::string md = read(dir / "report.md");
  EXPECT_NE(md.find("## Fig. 3: y against phi"), std::string::npos);
  EXPECT_NE(md.find("| claim \\| one | y = 2.97 < 3 | reproduced |"), std::string::npos) << md;
  EXPECT_NE(md.find("| claim two | off by 5 % | not reproduced |"), std::string::npos) << md;
  EXPECT_NE(md.find("1 findings reproduced, 0 partly, 1 not reproduced"), std::string::npos) << md;
  const std::string html = read(dir / "report.html");
  EXPECT_NE(html.find("<svg id=\"inlined\"></svg>"), std::string::npos);  // inlined, without the prologue
  EXPECT_EQ(html.find("<?xml"), std::string::npos);
  EXPECT_NE(html.find("y = 2.97 &lt; 3"), std::string::npos);  // escaped
}

}  // namespace
