// The event-driven engine's neighbour lists, at both entry widths: random additions and
// row replacements (as a rebuild does them) against a set of pairs, with the rows growing
// on the way; every row stays
// symmetric and starts a cache line, and a checkpoint round trip gives the same rows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "enskog/core/error.hpp"
#include "enskog/hard/neighbor_lists.hpp"
#include "enskog/serial/checkpoint.hpp"

namespace enskog {
namespace {

template <class Index>
class NeighborListsTest : public ::testing::Test {};
using IndexTypes = ::testing::Types<std::uint16_t, std::uint32_t>;
TYPED_TEST_SUITE(NeighborListsTest, IndexTypes);

// The rows of `lists` as a set of ordered pairs (i, j), each pair of the model twice.
template <class Lists>
std::set<std::pair<std::uint32_t, std::uint32_t>> pairs_of(const Lists& lists, std::uint32_t n) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> found;
  for (std::uint32_t i = 0; i < n; ++i) {
    for (std::uint32_t a = 0; a < lists.count(i); ++a) found.emplace(i, lists.row(i)[a]);
  }
  return found;
}

// Row i replaced by `now`, as a rebuild does it: the leaving and arriving neighbours
// worked out from the model, which then follows.
template <class Lists, class Model>
void replace_row(Lists& lists, Model& model, std::uint32_t i, const std::vector<std::uint32_t>& now) {
  std::vector<std::uint32_t> leaving, arriving;
  for (std::uint32_t a = 0; a < lists.count(i); ++a) {
    const std::uint32_t j = lists.row(i)[a];
    if (std::find(now.begin(), now.end(), j) == now.end()) leaving.push_back(j);
  }
  for (const std::uint32_t j : now) {
    if (!model.contains({i, j})) arriving.push_back(j);
  }
  lists.replace_row(i, now, leaving, arriving);
  for (const std::uint32_t j : leaving) {
    model.erase({i, j});
    model.erase({j, i});
  }
  for (const std::uint32_t j : arriving) {
    model.emplace(i, j);
    model.emplace(j, i);
  }
}

TYPED_TEST(NeighborListsTest, AddAndReplaceKeepTheRowsSymmetricThroughGrowth) {
  constexpr std::uint32_t n = 40;
  constexpr std::uint32_t spare = 4;
  NeighborLists<TypeParam> lists(n, 3, spare);
  const std::uint32_t first_capacity = lists.capacity();
  EXPECT_EQ(first_capacity % NeighborLists<TypeParam>::per_line, 0U);
  std::set<std::pair<std::uint32_t, std::uint32_t>> model;
  std::mt19937 random(11);
  std::uniform_int_distribution<std::uint32_t> particle(0, n - 1);
  for (int step = 0; step < 20000; ++step) {
    const std::uint32_t i = particle(random);
    const std::uint32_t j = particle(random);
    // Add more than replace for the first half, so the rows must grow; then the
    // replacements thin them out (each drops an eighth of a row and adds up to two).
    const bool add = (step < 10000) ? (random() % 4 != 0) : (random() % 4 == 0);
    if (add) {
      if (i == j || model.contains({i, j})) continue;
      lists.add_pair(i, j);
      model.emplace(i, j);
      model.emplace(j, i);
    } else {
      std::vector<std::uint32_t> now;
      for (std::uint32_t a = 0; a < lists.count(i); ++a) {
        if (random() % 8 != 0) now.push_back(lists.row(i)[a]);
      }
      for (int extra = 0; extra < 2; ++extra) {
        const std::uint32_t k = particle(random);
        if (k != i && std::find(now.begin(), now.end(), k) == now.end()) now.push_back(k);
      }
      replace_row(lists, model, i, now);
      ASSERT_TRUE(std::equal(now.begin(), now.end(), lists.row(i)));
      ASSERT_EQ(lists.count(i), now.size());
    }
  }
  EXPECT_GT(lists.capacity(), first_capacity);  // the rows grew
  EXPECT_EQ(lists.capacity() % NeighborLists<TypeParam>::per_line, 0U);
  EXPECT_EQ(pairs_of(lists, n), model);
  for (std::uint32_t i = 0; i < n; ++i) {
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(lists.row(i)) % 64, 0U) << "row " << i;
    EXPECT_LE(lists.count(i) + spare, lists.capacity());
  }
  EXPECT_FALSE(model.empty());
}

// A replacement that makes a full row fuller grows every row and keeps them all.
TYPED_TEST(NeighborListsTest, ReplacingARowGrowsTheRowsThatFill) {
  constexpr std::uint32_t n = 3 * NeighborLists<TypeParam>::per_line;
  NeighborLists<TypeParam> lists(n, 1, 2);
  const std::uint32_t first_capacity = lists.capacity();
  std::set<std::pair<std::uint32_t, std::uint32_t>> model;
  std::vector<std::uint32_t> everyone;
  for (std::uint32_t j = 1; j < n; ++j) everyone.push_back(j);
  replace_row(lists, model, 0, everyone);
  EXPECT_GE(lists.capacity(), n - 1 + 2);
  EXPECT_GT(lists.capacity(), first_capacity);
  EXPECT_EQ(pairs_of(lists, n), model);
}

TYPED_TEST(NeighborListsTest, CheckpointRoundTripGivesTheSameRows) {
  constexpr std::uint32_t n = 12;
  NeighborLists<TypeParam> lists(n, 4, 2);
  for (std::uint32_t i = 0; i < n; ++i) {
    for (std::uint32_t j = i + 1; j < n; j += 3) lists.add_pair(i, j);
  }
  {
    std::set<std::pair<std::uint32_t, std::uint32_t>> model = pairs_of(lists, n);
    std::vector<std::uint32_t> now(lists.row(5), lists.row(5) + lists.count(5));
    now.erase(now.begin() + 1);
    replace_row(lists, model, 5, now);
  }
  CheckpointWriter out;
  lists.save(out);
  CheckpointReader in(std::string(out.payload()), "memory");
  NeighborLists<TypeParam> restored(n, 4, 2);
  restored.restore(in, n);
  EXPECT_EQ(restored.capacity(), lists.capacity());
  EXPECT_EQ(pairs_of(restored, n), pairs_of(lists, n));
  for (std::uint32_t i = 0; i < n; ++i) {
    EXPECT_TRUE(std::equal(lists.row(i), lists.row(i) + lists.count(i), restored.row(i))) << "row " << i;
  }
}

TYPED_TEST(NeighborListsTest, RestoreRefusesListsOfAnotherSize) {
  constexpr std::uint32_t n = 6;
  NeighborLists<TypeParam> lists(n, 4, 2);
  lists.add_pair(0, 5);
  CheckpointWriter out;
  lists.save(out);
  CheckpointReader in(std::string(out.payload()), "memory");
  NeighborLists<TypeParam> smaller(4, 4, 2);
  EXPECT_THROW(smaller.restore(in, 4), Error);  // 4 counts expected, 6 stored
}

// Rows written as save() writes them, with j in i's row but not i in j's: refused.
TYPED_TEST(NeighborListsTest, RestoreRefusesAsymmetricLists) {
  constexpr std::uint32_t n = 3;
  const NeighborLists<TypeParam> shape(n, 4, 2);
  const std::uint32_t capacity = shape.capacity();
  const auto written = [&](bool symmetric) {
    std::vector<TypeParam> entries(n * capacity, 0);
    entries[0 * capacity] = 1;                 // 0 -> 1
    entries[1 * capacity] = 0;                 // 1 -> 0
    entries[1 * capacity + 1] = 2;             // 1 -> 2
    if (symmetric) entries[2 * capacity] = 1;  // 2 -> 1
    const std::vector<std::uint32_t> counts{1, 2, symmetric ? 1U : 0U};
    CheckpointWriter out;
    out.put(capacity);
    out.put(counts);
    out.put(entries);
    return std::string(out.payload());
  };
  {
    CheckpointReader in(written(true), "memory");
    NeighborLists<TypeParam> lists(n, 4, 2);
    EXPECT_NO_THROW(lists.restore(in, n));
    EXPECT_EQ(lists.count(1), 2U);
  }
  CheckpointReader in(written(false), "memory");
  NeighborLists<TypeParam> lists(n, 4, 2);
  EXPECT_THROW(lists.restore(in, n), Error);
}

}  // namespace
}  // namespace enskog
