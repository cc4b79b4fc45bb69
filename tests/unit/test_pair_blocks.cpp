// The pair loop's blocks: cut where the rows' work (a pair counted once, a pair whose
// partner lies in a later equal block cross_pair_weight times) passes each thread's
// share, whatever the number of threads and however the threads count it.
#include <gtest/gtest.h>

#include <vector>

#include "../paper_contact_law.hpp"
#include "enskog/core/parallel.hpp"
#include "enskog/init/initial_state.hpp"
#include "enskog/neighbor/verlet_list.hpp"
#include "enskog/soft/pair_forces.hpp"

namespace enskog {
namespace {

// The cuts by the rule, row after row on one thread.
std::vector<std::size_t> cuts_by_the_rule(const VerletList& list, int threads) {
  const std::size_t n = list.size();
  std::vector<double> work(n);
  double total = 0.0;
  for (int k = 0; k < threads; ++k) {
    const std::size_t end = chunk_edge(n, threads, k + 1);
    for (std::size_t i = chunk_edge(n, threads, k); i < end; ++i) {
      double w = 0.0;
      for (const std::uint32_t e : list.neighbors_of(i)) {
        w += (e >> VerletList::shift_bits) >= end ? PairForces::cross_pair_weight : 1.0;
      }
      work[i] = w;
      total += w;
    }
  }
  std::vector<std::size_t> cuts{0};
  double sum = 0.0;
  std::size_t i = 0;
  for (int k = 1; k < threads; ++k) {
    const double share = total * k / threads;
    while (i < n && sum + work[i] <= share) sum += work[i++];
    cuts.push_back(i);
  }
  cuts.push_back(n);
  return cuts;
}

TEST(PairBlocks, CutWhereTheRowsWorkPassesEachShare) {
  const NormalContactLaw law = testing::paper_contact_law(0.0);
  int uneven = 0;
  for (const double phi : {0.05, 0.3, 0.45}) {
    System s = make_positions("random", 2000, phi, 2.0, 7);
    VerletList list(law.range(), 0.2);
    list.build(s);
    for (const int threads : {2, 3, 4, 7}) {
      PairForces forces(threads);
      forces.prepare(s, list, law, 0.0, false);
      const std::vector<std::size_t> expected = cuts_by_the_rule(list, threads);
      for (int k = 0; k <= threads; ++k) {
        EXPECT_EQ(forces.block_begin(k), expected[static_cast<std::size_t>(k)])
            << "phi " << phi << ", " << threads << " threads, block " << k;
      }
      for (int k = 1; k < threads; ++k) uneven += forces.block_begin(k) != chunk_edge(s.size(), threads, k) ? 1 : 0;
    }
  }
  // Most cuts move away from the equal ones (the rule at work, not a degenerate case). Not
  // that the first block is the smallest, which the sparse gas's rows need not make it.
  EXPECT_GT(uneven, 30) << "of 36 cuts";
}

}  // namespace
}  // namespace enskog
