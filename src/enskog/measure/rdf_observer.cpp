#include "enskog/measure/rdf_observer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <numbers>

#include "enskog/core/error.hpp"
#include "enskog/core/parallel.hpp"
#include "enskog/neighbor/cell_list.hpp"
#include "enskog/neighbor/naive_search.hpp"

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#define ENSKOG_RDF_AVX2 1
#endif

namespace enskog {

RdfObserver::RdfObserver(double r_max, int bins, int every, int threads)
    : r_max_(r_max),
      every_(every < 1 ? 1 : every),
      threads_(threads < 1 ? 1 : threads),
      counts_(static_cast<std::size_t>(bins), 0.0) {}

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
    add_packed(inside, count);
  }
  // Bins count squared distances already inside r_max (room for them in the binner), in
  // the precision they come in.
  template <class Real>
  void add_packed(const Real* __restrict r2, std::size_t count) {
    const auto inv_width = static_cast<Real>(inv_width_);
    std::int32_t* __restrict b = bin_.data();
    for (std::size_t c = 0; c < count; ++c) b[c] = static_cast<std::int32_t>(std::sqrt(r2[c]) * inv_width);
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

#if defined(ENSKOG_RDF_AVX2)
namespace {

// For each mask of eight lanes, the lanes set, moved to the front (the compress that
// AVX2 lacks, as a permutation).
struct CompressTable {
  alignas(32) std::int32_t lanes[256][8];
  constexpr CompressTable() : lanes{} {
    for (int mask = 0; mask < 256; ++mask) {
      int k = 0;
      for (int lane = 0; lane < 8; ++lane) {
        if (((mask >> lane) & 1) != 0) lanes[mask][k++] = lane;
      }
    }
  }
};
constexpr CompressTable compress_table{};

// The squared nearest-image distances under r_max2 of (xi, yi, zi) to the m particles
// of x, y, z, packed into out (room for m + 8); returns how many. Eight pairs a step, in
// single precision: the positions' 24 bits put r within about 1e-6 L of its double value,
// which moves about one pair in (bin width) / (1e-6 L) into the bin beside, one in a
// thousand at N = 500 (g(r) changes far below its noise). Reads up to 7 entries past m:
// the arrays end in NaN, never under r_max2.
std::size_t pairs_within(float xi, float yi, float zi, const float* x, const float* y, const float* z, std::size_t m,
                         float length, float r_max2, float* out) {
  const __m256 l = _mm256_set1_ps(length), inv = _mm256_set1_ps(1.0F / length), limit = _mm256_set1_ps(r_max2);
  const __m256 xs = _mm256_set1_ps(xi), ys = _mm256_set1_ps(yi), zs = _mm256_set1_ps(zi);
  const auto nearest = [&](__m256 d) {
    return _mm256_fnmadd_ps(l, _mm256_round_ps(_mm256_mul_ps(d, inv), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC),
                            d);
  };
  std::size_t count = 0;
  for (std::size_t k = 0; k < m; k += 8) {
    const __m256 dx = nearest(_mm256_sub_ps(xs, _mm256_loadu_ps(x + k)));
    const __m256 dy = nearest(_mm256_sub_ps(ys, _mm256_loadu_ps(y + k)));
    const __m256 dz = nearest(_mm256_sub_ps(zs, _mm256_loadu_ps(z + k)));
    const __m256 r2 = _mm256_fmadd_ps(dz, dz, _mm256_fmadd_ps(dy, dy, _mm256_mul_ps(dx, dx)));
    const int mask = _mm256_movemask_ps(_mm256_cmp_ps(r2, limit, _CMP_LT_OQ));
    const __m256i lanes = _mm256_load_si256(reinterpret_cast<const __m256i*>(compress_table.lanes[mask]));
    _mm256_storeu_ps(out + count, _mm256_permutevar8x32_ps(r2, lanes));
    count += static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(mask)));
  }
  return count;
}

}  // namespace

void RdfObserver::count_all_pairs(const System& wrapped) {
  const auto& p = wrapped.particles;
  const std::size_t n = p.size();
  const std::size_t bins = counts_.size();
  std::vector<float> x(n + 8, std::numeric_limits<float>::quiet_NaN()), y(x), z(x);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = static_cast<float>(p.x[i]);
    y[i] = static_cast<float>(p.y[i]);
    z[i] = static_cast<float>(p.z[i]);
  }
  std::vector<float> r2(n + 8);
  PairBinner binner(r_max_, bins, n + 8);
  const auto length = static_cast<float>(wrapped.box.length());
  const auto r_max2 = static_cast<float>(r_max_ * r_max_);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const std::size_t count =
        pairs_within(x[i], y[i], z[i], &x[i + 1], &y[i + 1], &z[i + 1], n - i - 1, length, r_max2, r2.data());
    binner.add_packed(r2.data(), count);
  }
  binner.add_to(counts_);
}
#else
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
#endif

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
  const int nc = cells.cells_per_side();
  const double length = wrapped.box.length();
  // Slabs of cells in z per thread, each counting into its own integer rows; the rows are
  // added in slab order, and integer counts add exactly: the same g for any thread count.
  std::vector<PairBinner> binners(static_cast<std::size_t>(threads_), PairBinner(r_max_, counts_.size(), longest_row));
  for_each_chunk(static_cast<std::size_t>(nc), threads_, [&](std::size_t z_begin, std::size_t z_end, int k) {
    PairBinner& binner = binners[static_cast<std::size_t>(k)];
    std::vector<double> r2(longest_row);
    for (auto cz = static_cast<int>(z_begin); cz < static_cast<int>(z_end); ++cz) {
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
  });
  for (const PairBinner& binner : binners) binner.add_to(counts_);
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
