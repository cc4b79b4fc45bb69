// The cell list and the Verlet list find exactly the pairs of the naive O(N^2) search.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "enskog/core/parallel.hpp"
#include "enskog/core/rng.hpp"
#include "enskog/init/initial_state.hpp"
#include "enskog/neighbor/cell_list.hpp"
#include "enskog/neighbor/naive_search.hpp"
#include "enskog/neighbor/periodic_shift.hpp"
#include "enskog/neighbor/verlet_list.hpp"

namespace enskog {
namespace {

using PairSet = std::set<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>>;

// Normalised (i < j, shift of r_i - r_j) so two searches can be compared.
void insert(PairSet& set, std::uint32_t i, std::uint32_t j, std::uint32_t shift) {
  if (i > j) {
    std::swap(i, j);
    shift = 26 - shift;
  }
  EXPECT_TRUE(set.emplace(i, j, shift).second) << "pair visited twice: " << i << " " << j;
}

PairSet naive_pairs(const System& s, double cutoff) {
  PairSet set;
  naive_pair_search(s, cutoff, [&](auto i, auto j, auto sh) { insert(set, i, j, sh); });
  return set;
}

System random_gas(std::size_t n, double phi, std::uint64_t seed) {
  // Uniform random points (overlaps allowed): the search must not care.
  System s;
  s.particles.resize(n);
  s.box = Box(box_length_for(n, phi, 2.0));
  auto rng = make_rng(seed, RngStream::positions);
  for (std::size_t i = 0; i < n; ++i) {
    s.particles.set_position(
        i, {uniform01(rng) * s.box.length(), uniform01(rng) * s.box.length(), uniform01(rng) * s.box.length()});
  }
  return s;
}

class SearchAgreement : public ::testing::TestWithParam<std::tuple<double, bool>> {};

TEST_P(SearchAgreement, CellListEqualsNaive) {
  const auto [phi, packed] = GetParam();
  const System s = packed ? make_positions("random", 500, phi, 2.0, 7) : random_gas(1000, phi, 3);
  for (const double cutoff : {2.0, 2.2, 2.6}) {
    ASSERT_TRUE(CellList::usable(s.box.length(), cutoff));
    PairSet cells;
    CellList(s, cutoff).for_each_pair(s, cutoff, [&](auto i, auto j, auto sh) { insert(cells, i, j, sh); });
    const PairSet naive = naive_pairs(s, cutoff);
    if (packed && cutoff == 2.0) {
      EXPECT_TRUE(naive.empty()) << "a random packing must not overlap";
    } else {
      EXPECT_GT(naive.size(), 0U);
    }
    EXPECT_EQ(cells, naive) << "phi " << phi << " cutoff " << cutoff;
  }
}

TEST_P(SearchAgreement, VerletListEqualsNaive) {
  const auto [phi, packed] = GetParam();
  System s = packed ? make_positions("random", 500, phi, 2.0, 11) : random_gas(1000, phi, 5);
  VerletList list(2.0, 0.3, /*sort_by_cell=*/true);
  list.build(s);  // reorders the store: compare against the naive search of the new order
  PairSet verlet;
  for (std::uint32_t i = 0; i < s.size(); ++i) {
    for (const std::uint32_t e : list.neighbors_of(i)) {
      insert(verlet, i, e >> VerletList::shift_bits, e & VerletList::shift_mask);
    }
  }
  EXPECT_EQ(verlet, naive_pairs(s, 2.3));
}

INSTANTIATE_TEST_SUITE_P(States, SearchAgreement,
                         ::testing::Values(std::make_tuple(0.1, false), std::make_tuple(0.3, false),
                                           std::make_tuple(0.45, true), std::make_tuple(0.6, true)));

// A build by a team (two threads, each with a core here or not; three, more than this
// machine may have, meet at libgomp's barrier; or a team of one for all the chunks, as
// inside another parallel region) sorts the store as one thread does and makes the same
// rows and bands, and counts each row's partners past its chunk.
class ThreadedBuild : public ::testing::TestWithParam<std::tuple<int, bool>> {};

TEST_P(ThreadedBuild, EqualsSerialBuild) {
  const auto [threads, nested] = GetParam();
  System a = make_positions("random", 2048, 0.5, 2.0, 13);
  assign_maxwell_velocities(a, 1.0, 13);
  System b = a;
  VerletList serial(2.0, 0.2, true, 1);
  VerletList threaded(2.0, 0.2, true, threads);
  for (int build = 0; build < 2; ++build) {  // the second from a store already in cell order
    serial.build(a);
    if (nested) {
      // Nested regions are off by default: inside a region of two (an active one), the
      // build's region gets a team of one.
#pragma omp parallel num_threads(2)
      {
#pragma omp single
        threaded.build(b);
      }
    } else {
      threaded.build(b);
    }
    ASSERT_EQ(a.particles.id, b.particles.id);
    for (const auto array : {&Particles::x, &Particles::y, &Particles::z, &Particles::vx, &Particles::vy,
                             &Particles::vz, &Particles::fx, &Particles::fy, &Particles::fz}) {
      ASSERT_EQ(a.particles.*array, b.particles.*array);
    }
    ASSERT_TRUE(std::ranges::equal(serial.reference_x(), threaded.reference_x()));
    ASSERT_EQ(serial.pair_count(), threaded.pair_count());
    const std::size_t n = a.size();
    for (std::size_t i = 0; i < n; ++i) {
      const auto r1 = serial.neighbors_of(i);
      const auto r2 = threaded.neighbors_of(i);
      ASSERT_TRUE(std::equal(r1.begin(), r1.end(), r2.begin(), r2.end())) << "row " << i;
    }
    ASSERT_TRUE(std::ranges::equal(serial.band_entries(), threaded.band_entries()));
    ASSERT_TRUE(std::ranges::equal(serial.band_owners(), threaded.band_owners()));
    ASSERT_EQ(threaded.chunks(), threads);
    for (int k = 0; k < threads; ++k) {
      const std::size_t end = chunk_edge(n, threads, k + 1);
      for (std::size_t i = chunk_edge(n, threads, k); i < end; ++i) {
        const auto row = threaded.neighbors_of(i);
        const auto later =
            std::ranges::count_if(row, [&](std::uint32_t e) { return (e >> VerletList::shift_bits) >= end; });
        ASSERT_EQ(threaded.later_partners(i), static_cast<std::uint32_t>(later)) << "row " << i;
      }
    }
    // Moved on, as between builds of a run.
    for (std::size_t i = 0; i < n; ++i) {
      for (System* s : {&a, &b}) s->particles.x[i] += 0.05 * std::sin(static_cast<double>(i));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Threads, ThreadedBuild,
                         ::testing::Values(std::make_tuple(2, false), std::make_tuple(3, false),
                                           std::make_tuple(2, true)));

// The band view names the same pairs as the rows, row by row in their order; each band's
// rows ascend; and each pair sits in the band of its distance at the build: band b's
// pairs were at least cutoff + b w apart, w = skin / bands, and closer than
// cutoff + (b + 1) w unless in the last band. Checked for a cell-sorted build, a build
// from the pair search, and a list restored from a checkpoint.
void expect_band_view_matches_rows(const VerletList& list, const System& s) {
  const std::size_t n = list.size();
  ASSERT_EQ(list.band_entries().size(), list.pair_count());
  ASSERT_EQ(list.band_owners().size(), list.pair_count());
  ASSERT_EQ(list.band_begin(0, 0), 0U);
  ASSERT_EQ(list.band_begin(VerletList::bands - 1, n), list.pair_count());
  const double w = list.skin() / static_cast<double>(VerletList::bands);
  const auto shifts = shift_table(s.box);
  std::vector<std::vector<std::uint32_t>> rows(n);
  std::vector<std::size_t> per_band(VerletList::bands, 0);
  for (std::size_t b = 0; b < VerletList::bands; ++b) {
    if (b > 0) ASSERT_EQ(list.band_begin(b, 0), list.band_begin(b - 1, n));
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_LE(list.band_begin(b, i), list.band_begin(b, i + 1));
      for (std::size_t k = list.band_begin(b, i); k < list.band_begin(b, i + 1); ++k) {
        ASSERT_EQ(list.band_owners()[k], i) << "entry " << k;
        const std::uint32_t e = list.band_entries()[k];
        const std::uint32_t j = e >> VerletList::shift_bits;
        const Vec3& sh = shifts[e & VerletList::shift_mask];
        const auto& x0 = list.reference_x();
        const auto& y0 = list.reference_y();
        const auto& z0 = list.reference_z();
        const double r = std::sqrt(std::pow(x0[i] - x0[j] + sh.x, 2) + std::pow(y0[i] - y0[j] + sh.y, 2) +
                                   std::pow(z0[i] - z0[j] + sh.z, 2));
        if (b > 0) EXPECT_GE(r - list.cutoff(), static_cast<double>(b) * w - 1e-12) << "entry " << k;
        if (b + 1 < VerletList::bands) EXPECT_LT(r - list.cutoff(), static_cast<double>(b + 1) * w + 1e-12);
        rows[i].push_back(e);
        ++per_band[b];
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const auto row = list.neighbors_of(i);
    std::vector<std::uint32_t> sorted_row(row.begin(), row.end());
    std::sort(sorted_row.begin(), sorted_row.end());
    std::sort(rows[i].begin(), rows[i].end());
    ASSERT_EQ(rows[i], sorted_row) << "row " << i;
  }
  for (std::size_t b = 0; b < VerletList::bands; ++b) EXPECT_GT(per_band[b], 0U) << "band " << b;
}

TEST(VerletList, BandViewMatchesRows) {
  for (const bool sorted : {true, false}) {
    System s = make_positions("random", 500, 0.45, 2.0, 17);
    VerletList list(2.0, 0.2, sorted);
    list.build(s);
    ASSERT_GT(list.pair_count(), 500U);
    expect_band_view_matches_rows(list, s);

    enskog::CheckpointWriter out;
    list.save_state(out);
    enskog::CheckpointReader in(std::string(out.payload()), "test");
    VerletList restored(2.0, 0.2, sorted);
    restored.restore_state(in, s.size(), s.box);
    ASSERT_EQ(restored.pair_count(), list.pair_count());
    expect_band_view_matches_rows(restored, s);
  }
}

// A restored entry's shift code indexes the 27-entry shift table: one past it (a
// checkpoint changed with its checksum made anew) is refused, not read.
TEST(VerletList, RestoreRejectsAShiftCodePastTheTable) {
  System s = make_positions("random", 500, 0.45, 2.0, 17);
  VerletList list(2.0, 0.2);
  list.build(s);
  enskog::CheckpointWriter out;
  list.save_state(out);
  std::string bytes(out.payload());
  // The tag (its length and 11 letters), the build count, the offsets (a count and n + 1
  // of them), the entries' count: then the first entry.
  const std::size_t first_entry = 8 + 11 + 8 + 8 + 4 * (s.size() + 1) + 8;
  std::uint32_t entry = 0;
  std::memcpy(&entry, bytes.data() + first_entry, sizeof entry);
  ASSERT_FALSE(list.neighbors_of(0).empty());
  ASSERT_EQ(entry, list.neighbors_of(0)[0]);  // the place above is the first entry
  for (const std::uint32_t code : {26U, 27U}) {
    const std::uint32_t changed = (entry & ~VerletList::shift_mask) | code;
    std::memcpy(bytes.data() + first_entry, &changed, sizeof changed);
    enskog::CheckpointReader in(bytes, "test");
    VerletList restored(2.0, 0.2);
    if (code == 26U) {
      EXPECT_NO_THROW(restored.restore_state(in, s.size(), s.box));
    } else {
      EXPECT_THROW(restored.restore_state(in, s.size(), s.box), enskog::Error);
    }
  }
}

TEST(VerletList, RebuildCriterionIsHalfTheSkin) {
  System s = random_gas(200, 0.2, 1);
  VerletList list(2.0, 0.4);
  list.build(s);
  EXPECT_FALSE(list.needs_rebuild(s));
  s.particles.x[17] += 0.19;
  EXPECT_FALSE(list.needs_rebuild(s));
  s.particles.x[17] += 0.02;
  EXPECT_TRUE(list.needs_rebuild(s));
}

TEST(VerletList, ReorderKeepsIdentity) {
  System s = random_gas(300, 0.3, 2);
  const System before = s;
  VerletList(2.0, 0.2).build(s);
  for (std::size_t k = 0; k < s.size(); ++k) {
    const std::uint32_t id = s.particles.id[k];
    EXPECT_DOUBLE_EQ(s.particles.x[k], before.box.wrap(before.particles.x[id]));
  }
}

}  // namespace
}  // namespace enskog
