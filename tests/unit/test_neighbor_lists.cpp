// The event-driven engine's neighbour lists, at both entry widths: random additions and
// removals against a set of pairs, with the rows growing on the way; every row stays
// symmetric and starts a cache line, and a checkpoint round trip gives the same rows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <set>
#include <utility>

#include "enskog/core/error.hpp"
#include "enskog/hard/neighbor_lists.hpp"
#include "enskog/io/checkpoint.hpp"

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

TYPED_TEST(NeighborListsTest, AddAndRemoveKeepTheRowsSymmetricThroughGrowth) {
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
    // Add more than remove for the first half, so the rows must grow; then thin them out.
    const bool add = (step < 10000) ? (random() % 4 != 0) : (random() % 4 == 0);
    if (add) {
      if (i == j || model.contains({i, j})) continue;
      lists.add_pair(i, j);
      model.emplace(i, j);
      model.emplace(j, i);
    } else if (lists.count(i) > 0) {
      const std::uint32_t a = random() % lists.count(i);
      const std::uint32_t partner = lists.row(i)[a];
      lists.remove_pair(i, a);
      model.erase({i, partner});
      model.erase({partner, i});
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

TYPED_TEST(NeighborListsTest, CheckpointRoundTripGivesTheSameRows) {
  constexpr std::uint32_t n = 12;
  NeighborLists<TypeParam> lists(n, 4, 2);
  for (std::uint32_t i = 0; i < n; ++i) {
    for (std::uint32_t j = i + 1; j < n; j += 3) lists.add_pair(i, j);
  }
  lists.remove_pair(5, 1);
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

}  // namespace
}  // namespace enskog
