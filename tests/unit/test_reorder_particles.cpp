// reorder_particles moves every array of the store, and the ids, by the permutation, on
// any number of threads and with a scratch kept from a call for another size.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <vector>

#include "enskog/core/particles.hpp"
#include "enskog/core/rng.hpp"

namespace enskog {
namespace {

TEST(ReorderParticles, EveryArrayAndIdFollowsThePermutation) {
  std::vector<double> scratch;
  for (const std::size_t n : {std::size_t{1001}, std::size_t{37}, std::size_t{0}}) {
    for (const int threads : {1, 2, 3}) {
      Particles p(n);
      const std::array<ParticleArray*, 9> arrays{&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.fx, &p.fy, &p.fz};
      for (std::size_t a = 0; a < arrays.size(); ++a) {
        for (std::size_t i = 0; i < n; ++i) (*arrays[a])[i] = static_cast<double>(1000 * a + i) + 0.25;
      }
      for (std::size_t i = 0; i < n; ++i) p.id[i] = static_cast<std::uint32_t>(7 * i + 3);
      std::vector<std::uint32_t> order(n);
      std::iota(order.begin(), order.end(), 0U);
      Rng rng(n + static_cast<std::size_t>(threads));
      std::shuffle(order.begin(), order.end(), rng);
      const auto* x_data = p.x.data();
      reorder_particles(p, order, threads, scratch);
      EXPECT_EQ(p.x.data(), x_data) << "in place";
      for (std::size_t a = 0; a < arrays.size(); ++a) {
        for (std::size_t k = 0; k < n; ++k) {
          ASSERT_EQ((*arrays[a])[k], static_cast<double>(1000 * a + order[k]) + 0.25)
              << "array " << a << ", new index " << k << ", " << threads << " threads, n " << n;
        }
      }
      for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(p.id[k], 7 * order[k] + 3) << k;
    }
  }
}

}  // namespace
}  // namespace enskog
