// The radial distribution's normalisation: points placed uniformly at random (an ideal
// gas) have g(r) = 1 at every r. With few particles the density each one sees is
// (N - 1) / V, not N / V: at N = 20 the two differ by 5 %, far beyond this test's
// statistical error. The pairs it counts are those of a direct count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "enskog/core/rng.hpp"
#include "enskog/measure/rdf_observer.hpp"

namespace enskog {
namespace {

TEST(RdfObserver, AnIdealGasHasGOfOneWithFewParticles) {
  const std::size_t n = 20;
  const double length = 20.0;
  RdfObserver observer(8.0, 8, 1);
  auto rng = make_rng(11, RngStream::positions);
  for (int k = 0; k < 20000; ++k) {
    System s;
    s.particles.resize(n);
    s.box = Box(length);
    for (std::size_t i = 0; i < n; ++i) {
      s.particles.set_position(i, {length * uniform01(rng), length * uniform01(rng), length * uniform01(rng)});
    }
    Sample sample;
    sample.measuring = true;
    sample.system = &s;
    observer.observe(sample);
  }
  const auto g = observer.g();
  ASSERT_EQ(g.size(), 8U);
  // The outer bins hold the most pairs: their mean is 1 within 1 % (about 10 standard
  // errors from 0.95, the value with N / V).
  double mean = 0.0;
  for (std::size_t k = 4; k < g.size(); ++k) mean += g[k] / 4.0;
  EXPECT_NEAR(mean, 1.0, 0.01);
}

// Both ways of counting pairs (every pair, or by cells where the box holds five cells of
// r_max a side) bin the same pairs as a direct count by the nearest image. Every pair's
// distance takes single precision on the all-pairs path where AVX2 is at hand: a pair
// within 2e-6 L of a bin edge (a few float roundings of positions up to L) may fall on
// either side, and no other may move. The cell path counts exactly.
TEST(RdfObserver, CountsTheSamePairsAsADirectCount) {
  const std::size_t n = 3000;
  const double length = 20.0;
  auto rng = make_rng(5, RngStream::positions);
  System s;
  s.particles.resize(n);
  s.box = Box(length);
  for (std::size_t i = 0; i < n; ++i) {
    s.particles.set_position(i, {length * uniform01(rng), length * uniform01(rng), length * uniform01(rng)});
  }
  for (const double r_max : {3.0, 5.0}) {  // 6 cells a side, and 4: every pair
    const int bins = 60;
    const double slack = r_max == 5.0 ? 2e-6 * length : 0.0;
    RdfObserver observer(r_max, bins, 1);
    Sample sample;
    sample.measuring = true;
    sample.system = &s;
    observer.observe(sample);
    std::vector<double> pairs(bins, 0.0), edge(bins + 1, 0.0);  // edge[k]: pairs at the edge below bin k
    const auto& p = s.particles;
    const double width = r_max / bins;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        double d2 = 0.0;
        for (const double d : {p.x[i] - p.x[j], p.y[i] - p.y[j], p.z[i] - p.z[j]}) {
          const double e = d - length * std::round(d / length);
          d2 += e * e;
        }
        const double t = std::sqrt(d2) / width;
        if (std::abs(t - std::round(t)) * width < slack) {
          const auto at = static_cast<std::size_t>(std::round(t));
          if (at <= static_cast<std::size_t>(bins)) edge[at] += 1.0;
          continue;
        }
        const auto k = static_cast<std::size_t>(t);
        if (k < pairs.size()) pairs[k] += 1.0;
      }
    }
    const auto g = observer.g();
    const double density = static_cast<double>(n - 1) / (length * length * length);
    double at_edges = 0.0, inside = 0.0;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const double r0 = static_cast<double>(k) * width;
      const double shell = 4.0 / 3.0 * std::numbers::pi * (std::pow(r0 + width, 3) - std::pow(r0, 3));
      const double counted = g[k] * static_cast<double>(n) * density * shell / 2.0;
      EXPECT_GE(counted, pairs[k] - 1e-6) << "r_max " << r_max << ", bin " << k;
      EXPECT_LE(counted, pairs[k] + edge[k] + edge[k + 1] + 1e-6) << "r_max " << r_max << ", bin " << k;
      at_edges += edge[k];
      inside += pairs[k];
    }
    // The allowance is small: about 0.1 % of the pairs inside r_max sit that near an edge.
    EXPECT_LE(at_edges, 2e-3 * inside) << "r_max " << r_max;
    // Threads share the cell path's search and count the same pairs into the same bins
    // (the all-pairs path takes one thread).
    if (r_max == 5.0) continue;
    for (const int threads : {2, 3}) {
      RdfObserver shared(r_max, bins, 1, threads);
      shared.observe(sample);
      EXPECT_EQ(shared.g(), g) << "r_max " << r_max << ", " << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace enskog
