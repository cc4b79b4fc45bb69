// The pair loop reads only the Verlet list's bands that the particles' displacements
// since the build can have brought within range (VerletList::bands_in_reach): the forces
// and pair sums are then the same, bit for bit, as from every band, for contact and
// cohesive laws and in a sheared box whose offset moved. And the bound is not loose by
// construction: claiming a smaller displacement than the real one loses pairs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "../paper_contact_law.hpp"
#include "enskog/contact/normal_contact_law.hpp"
#include "enskog/core/rng.hpp"
#include "enskog/init/initial_state.hpp"
#include "enskog/neighbor/verlet_list.hpp"
#include "enskog/soft/pair_forces.hpp"

namespace enskog {
namespace {

using testing::paper_contact_law;

// A random gas with random velocities (the dashpot reads them), seeded.
System moving_gas(std::size_t n, double phi, std::uint64_t seed) {
  System s = make_positions("random", n, phi, 2.0, seed);
  Rng rng = make_rng(seed, RngStream::velocities);
  for (std::size_t i = 0; i < n; ++i) {
    s.particles.vx[i] = 2.0 * uniform01(rng) - 1.0;
    s.particles.vy[i] = 2.0 * uniform01(rng) - 1.0;
    s.particles.vz[i] = 2.0 * uniform01(rng) - 1.0;
  }
  return s;
}

// Moves every particle by a random vector no longer than step; returns the largest move.
double displace(System& s, double step, std::uint64_t seed) {
  Rng rng = make_rng(seed, RngStream::positions);
  double largest = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double dx = (2.0 * uniform01(rng) - 1.0) * step / std::sqrt(3.0);
    const double dy = (2.0 * uniform01(rng) - 1.0) * step / std::sqrt(3.0);
    const double dz = (2.0 * uniform01(rng) - 1.0) * step / std::sqrt(3.0);
    s.particles.x[i] += dx;
    s.particles.y[i] += dy;
    s.particles.z[i] += dz;
    largest = std::max(largest, std::sqrt(dx * dx + dy * dy + dz * dz));
  }
  return largest;
}

bool same_forces(const System& a, const System& b) {
  const auto& p = a.particles;
  const auto& q = b.particles;
  return p.fx == q.fx && p.fy == q.fy && p.fz == q.fz;
}

bool same_sums(const PairSums& a, const PairSums& b) {
  return a.virial_contact == b.virial_contact && a.virial_cohesive == b.virial_cohesive &&
         a.dissipation == b.dissipation && a.potential == b.potential && a.contacts == b.contacts &&
         a.max_overlap == b.max_overlap && a.kicked_speed2 == b.kicked_speed2 &&
         a.stress_contact.xy == b.stress_contact.xy && a.stress_cohesive.xx == b.stress_cohesive.xx;
}

// Forces from the bands in reach of `claimed` against those from every band; reach gets
// how many bands were read.
bool reach_reads_all_it_must(System& s, const VerletList& list, const NormalContactLaw& law, double claimed,
                             int threads, std::size_t& reach) {
  reach = list.bands_in_reach(claimed, s.box);
  System all = s;
  const PairSums from_reach = PairForces(threads).compute(s, list, law, 1e-4, true, reach);
  const PairSums from_all = PairForces(threads).compute(all, list, law, 1e-4, true, VerletList::bands);
  return same_forces(s, all) && same_sums(from_reach, from_all);
}

TEST(VerletBands, BandsOutOfReachHoldNoPairInRange) {
  const double skin = 0.1;
  for (const double hamaker : {0.0, 3e-10}) {
    for (const int threads : {1, 2}) {
      const NormalContactLaw law = paper_contact_law(hamaker);
      System s = moving_gas(2000, 0.5, 11);
      VerletList list(law.range(), skin);
      list.build(s);
      std::size_t fewest = VerletList::bands;
      // Moves up to skin/2, where the list would be rebuilt.
      for (const double step : {0.004, 0.012, 0.025, 0.049}) {
        System moved = s;
        const double largest = displace(moved, step, 3);
        std::size_t reach = 0;
        EXPECT_TRUE(reach_reads_all_it_must(moved, list, law, largest, threads, reach))
            << "A " << hamaker << ", threads " << threads << ", move " << step;
        fewest = std::min(fewest, reach);
      }
      EXPECT_LT(fewest, VerletList::bands / 2);  // small moves leave most bands out
      // Claiming a quarter of the real move leaves out bands that do hold pairs in range.
      System moved = s;
      const double largest = displace(moved, 0.049, 3);
      std::size_t reach = 0;
      EXPECT_FALSE(reach_reads_all_it_must(moved, list, law, 0.25 * largest, threads, reach));
      EXPECT_EQ(list.bands_in_reach(std::numeric_limits<double>::infinity(), s.box), VerletList::bands);
    }
  }
}

// Two spheres head on: at the build 3.5 band widths beyond the cutoff (band 3), each
// then moves 1.8 widths towards the other, so that they overlap. A bound that counted
// one displacement instead of two would leave band 3 out and lose the contact.
TEST(VerletBands, TwoSpheresClosingHeadOnStayInReach) {
  const NormalContactLaw law = paper_contact_law(0.0);
  const double skin = 0.1;
  const double w = skin / static_cast<double>(VerletList::bands);
  System s;
  s.particles.resize(2);
  s.box = Box(20.0);
  const double r0 = law.range() + 3.5 * w;
  s.particles.set_position(0, {10.0 - 0.5 * r0, 10.0, 10.0});
  s.particles.set_position(1, {10.0 + 0.5 * r0, 10.0, 10.0});
  VerletList list(law.range(), skin);
  list.build(s);
  ASSERT_EQ(list.pair_count(), 1U);
  ASSERT_EQ(list.band_begin(3, 0), 0U);  // the pair is the first entry of band 3
  ASSERT_EQ(list.band_begin(3, 2), 1U);
  const double move = 1.8 * w;
  const std::size_t left = s.particles.x[0] < s.particles.x[1] ? 0 : 1;  // the build may reorder them
  s.particles.x[left] += move;
  s.particles.x[1 - left] -= move;
  std::size_t reach = 0;
  EXPECT_TRUE(reach_reads_all_it_must(s, list, law, move, 1, reach));
  EXPECT_EQ(reach, 4U);
  EXPECT_GT(std::abs(s.particles.fx[0]), 0.0);            // they touch
  EXPECT_LT(list.bands_in_reach(0.5 * move, s.box), 4U);  // half the closing: band 3 left out
}

// In a sheared box a pair across the sliding boundary also closes by the offset's change:
// with no particle moved, the reach grows with it, and reading only the first band (as a
// reach blind to the offset would) loses pairs.
TEST(VerletBands, ShearOffsetCountsTowardsTheReach) {
  const NormalContactLaw law = paper_contact_law(0.0);
  System s = moving_gas(2000, 0.5, 12);
  s.box.set_shear_rate(0.05);
  VerletList list(law.range(), 0.1);
  list.build(s);
  EXPECT_EQ(list.bands_in_reach(0.0, s.box), 1U);
  s.box.set_shear_offset(s.box.shear_offset() + 0.03);
  std::size_t reach = 0;
  EXPECT_TRUE(reach_reads_all_it_must(s, list, law, 0.0, 1, reach));
  EXPECT_GT(reach, 1U);
  EXPECT_LT(reach, VerletList::bands);
  System first_band = s;
  System all = s;
  PairForces(1).compute(first_band, list, law, 0.0, true, 1);
  PairForces(1).compute(all, list, law, 0.0, true, VerletList::bands);
  EXPECT_FALSE(same_forces(first_band, all));
}

}  // namespace
}  // namespace enskog
