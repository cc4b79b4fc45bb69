#include "enskog/measure/rdf_observer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include "enskog/core/error.hpp"
#include "enskog/neighbor/cell_list.hpp"
#include "enskog/neighbor/naive_search.hpp"

namespace enskog {

RdfObserver::RdfObserver(double r_max, int bins, int every)
    : r_max_(r_max), every_(every < 1 ? 1 : every), counts_(static_cast<std::size_t>(bins), 0.0) {}

void RdfObserver::observe(const Sample& sample) {
  if (!sample.measuring || (seen_++ % static_cast<std::uint64_t>(every_)) != 0) return;
  // Pair searches need wrapped positions; the store itself is left untouched.
  System wrapped = *sample.system;
  wrap_positions(wrapped);
  // The cell list, where its 27-cell stencil covers under a quarter of the box (five
  // cells a side or more); else every pair (N = 500 at r_max = 3 d).
  if (static_cast<int>(wrapped.box.length() / r_max_) >= 5) {
    count_pairs_by_cells(wrapped);
  } else {
    count_all_pairs(wrapped);
  }
  n_ = wrapped.size();
  // Each particle sees N - 1 others: an ideal gas has g = 1 only with (N - 1) / V.
  density_ = static_cast<double>(n_ - 1) / wrapped.box.volume();
  diameter_ = wrapped.diameter;
  ++taken_;
}

namespace {

// Counts rows of squared pair distances into bins of g(r), without a branch on the
// distance (a quarter of the pairs fall inside r_max at random: a branch on it was
// mispredicted that often): those inside r_max are packed by moving the end on only for
// them, and only they get a square root and a bin, in a loop that vectorises.
class PairBinner {
 public:
  PairBinner(double r_max, std::size_t bins, std::size_t longest_row)
      : inv_width_(static_cast<double>(bins) / r_max),
        r_max2_(r_max * r_max),
        inside_(longest_row),
        bin_(longest_row),
        row_(bins + 1, 0) {}
  void add(const double* __restrict r2, std::size_t m) {
    std::size_t count = 0;
    double* __restrict inside = inside_.data();
    for (std::size_t j = 0; j < m; ++j) {
      inside[count] = r2[j];
      count += static_cast<std::size_t>(r2[j] < r_max2_);
    }
    std::int32_t* __restrict b = bin_.data();
    for (std::size_t c = 0; c < count; ++c) b[c] = static_cast<std::int32_t>(std::sqrt(inside[c]) * inv_width_);
    // r < r_max puts the bin below bins but for rounding at the edge: the extra bin.
    for (std::size_t c = 0; c < count; ++c) ++row_[static_cast<std::size_t>(b[c])];
  }
  // Adds two counts a pair (one for i, one for j) to counts.
  void add_to(std::vector<double>& counts) const {
    for (std::size_t k = 0; k < counts.size(); ++k) counts[k] += 2.0 * row_[k];
  }

 private:
  double inv_width_, r_max2_;
  std::vector<double> inside_;
  std::vector<std::int32_t> bin_;
  std::vector<std::uint32_t> row_;
};

// |r_i - (r_j + o)|^2 for the m particles j of xs, ys, zs, into r2 (vectorises).
void offset_distances(double xi, double yi, double zi, const double* __restrict xs, const double* __restrict ys,
                      const double* __restrict zs, std::size_t m, Vec3 o, double* __restrict r2) {
  for (std::size_t k = 0; k < m; ++k) {
    const double dx = xi - (xs[k] + o.x);
    const double dy = yi - (ys[k] + o.y);
    const double dz = zi - (zs[k] + o.z);
    r2[k] = dx * dx + dy * dy + dz * dz;
  }
}

}  // namespace

void RdfObserver::count_all_pairs(const System& wrapped) {
  const auto n = static_cast<std::uint32_t>(wrapped.size());
  PairBinner binner(r_max_, counts_.size(), n);
  std::vector<double> r2(n);
  for (std::uint32_t i = 0; i + 1 < n; ++i) {
    nearest_image_distances(wrapped, i, r2.data());
    binner.add(r2.data(), n - i - 1);
  }
  binner.add_to(counts_);
}

// Pairs by cells of at least r_max: the particles sorted by cell into contiguous arrays,
// so that each particle's row of distances to its own cell (after it) and the 13 cells of
// the half stencil is worked out in loops that vectorise.
void RdfObserver::count_pairs_by_cells(const System& wrapped) {
  const CellList cells(wrapped, r_max_);
  const auto& p = wrapped.particles;
  const auto& order = cells.order();
  const auto& start = cells.cell_start();
  const std::size_t n = order.size();
  std::vector<double> xs(n), ys(n), zs(n);
  for (std::size_t a = 0; a < n; ++a) {
    xs[a] = p.x[order[a]];
    ys[a] = p.y[order[a]];
    zs[a] = p.z[order[a]];
  }
  std::size_t most = 0;
  for (std::size_t c = 0; c + 1 < start.size(); ++c) most = std::max<std::size_t>(most, start[c + 1] - start[c]);
  const std::size_t longest_row = 14 * most;
  PairBinner binner(r_max_, counts_.size(), longest_row);
  std::vector<double> r2(longest_row);
  const int nc = cells.cells_per_side();
  const double length = wrapped.box.length();
  for (int cz = 0; cz < nc; ++cz) {
    for (int cy = 0; cy < nc; ++cy) {
      for (int cx = 0; cx < nc; ++cx) {
        const std::size_t home = cells.cell_index(cx, cy, cz);
        for (std::size_t a = start[home]; a < start[home + 1]; ++a) {
          std::size_t m = start[home + 1] - a - 1;
          offset_distances(xs[a], ys[a], zs[a], &xs[a + 1], &ys[a + 1], &zs[a + 1], m, {}, r2.data());
          cells.for_each_half_stencil_cell(cx, cy, cz, [&](std::size_t other, int sx, int sy, int sz) {
            // r_j's image is r_j - s L.
            const Vec3 offset{-sx * length, -sy * length, -sz * length};
            const std::size_t b0 = start[other], b1 = start[other + 1];
            offset_distances(xs[a], ys[a], zs[a], &xs[b0], &ys[b0], &zs[b0], b1 - b0, offset, r2.data() + m);
            m += b1 - b0;
          });
          binner.add(r2.data(), m);
        }
      }
    }
  }
  binner.add_to(counts_);
}

void RdfObserver::save_state(CheckpointWriter& out) {
  out.tag("rdf");
  out.put(seen_);
  out.put(taken_);
  out.put(density_);
  out.put(n_);
  out.put(diameter_);
  out.put(counts_);
}

void RdfObserver::restore_state(CheckpointReader& in) {
  in.expect_tag("rdf");
  in.get(seen_);
  in.get(taken_);
  in.get(density_);
  in.get(n_);
  in.get(diameter_);
  in.get_sized(counts_, counts_.size(), "the rdf histogram");
}

std::vector<double> RdfObserver::g() const {
  std::vector<double> g(counts_.size(), 0.0);
  if (taken_ == 0) return g;
  const double width = bin_width();
  for (std::size_t k = 0; k < counts_.size(); ++k) {
    const double r0 = static_cast<double>(k) * width;
    const double shell = 4.0 / 3.0 * std::numbers::pi * (std::pow(r0 + width, 3) - std::pow(r0, 3));
    g[k] = counts_[k] / (static_cast<double>(taken_) * static_cast<double>(n_) * density_ * shell);
  }
  return g;
}

double RdfObserver::contact_value(double diameter) const {
  const auto g_r = g();
  const double width = bin_width();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int m = 0;
  for (std::size_t k = 0; k < g_r.size(); ++k) {
    const double r = (static_cast<double>(k) + 0.5) * width;
    if (r < diameter || r > 1.1 * diameter) continue;
    sx += r;
    sy += g_r[k];
    sxx += r * r;
    sxy += r * g_r[k];
    ++m;
  }
  if (m < 2) return m == 1 ? sy : 0.0;
  const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
  return (sy - slope * sx) / m + slope * diameter;
}

void RdfObserver::finish(const std::filesystem::path& dir, nlohmann::json& summary) {
  if (taken_ == 0) return;
  const auto path = dir / "rdf.csv";
  std::ofstream out(path);
  if (!out) throw Error("cannot write " + path.string());
  out << "r,g\n";
  const auto g_r = g();
  for (std::size_t k = 0; k < g_r.size(); ++k)
    out << fmt::format("{:.6f},{:.6g}\n", (static_cast<double>(k) + 0.5) * bin_width(), g_r[k]);
  summary["rdf"] = {{"file", "rdf.csv"},
                    {"samples", taken_},
                    {"r_max", r_max_},
                    {"bins", counts_.size()},
                    {"contact_value", contact_value(diameter_)}};
}

}  // namespace enskog
