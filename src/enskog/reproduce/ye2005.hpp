// `enskog reproduce ye2005`: the simulations behind Figs 1-13 of Ye, van der Hoef &
// Kuipers (2005) as one sweep (OUT/runs/, resumable), then per figure the plotted data
// (OUT/data/figNN.csv), the figure (figNN.png, .svg by gnuplot), the paper's findings set
// against our measurements (report.md, report.html), and the cohesion closure fit
// (closure.json).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace enskog::reproduce {

struct ReproduceOptions {
  std::filesystem::path out_dir;
  bool full = false;                         // the paper's run lengths and point density
  int parallel = 0;                          // points at once; 0: one per core
  bool progress = false;                     // status line on a terminal
  bool log = true;                           // a line per finished point
  bool force = false;                        // write into a non-empty directory that holds no reproduction
  std::vector<double> fit_powers{3.0, 4.0};  // the closure y3 = sum C_i phi^i
  std::string command;                       // as typed, for the report
};

struct ReproduceResult {
  int reproduced = 0;
  int partly = 0;
  int not_reproduced = 0;
  int failed_points = 0;
  std::filesystem::path report;
};

ReproduceResult reproduce_ye2005(const ReproduceOptions& options);

}  // namespace enskog::reproduce
