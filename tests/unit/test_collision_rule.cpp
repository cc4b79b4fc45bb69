// The hard-sphere kinematics (hard/collision_rule.hpp) against their closed forms, their
// packed form (hard/simd.hpp) against the scalar one, and the event calendar
// (hard/event_calendar.hpp) against a brute-force minimum.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "enskog/core/rng.hpp"
#include "enskog/core/units.hpp"
#include "enskog/hard/collision_rule.hpp"
#include "enskog/hard/event_calendar.hpp"
#include "enskog/hard/simd.hpp"

namespace enskog {
namespace {

constexpr double d = units::diameter;
constexpr double m = units::mass;

Vec3 gaussian_vector(Rng& rng, double sigma) {
  std::normal_distribution<double> g(0.0, sigma);
  const double x = g(rng);
  const double y = g(rng);
  return {x, y, g(rng)};
}

Vec3 unit_vector(Rng& rng) {
  Vec3 u = gaussian_vector(rng, 1.0);
  return u * (1.0 / norm(u));
}

// A random pair in contact (|r_ij| = d) that approaches: (v_i - v_j) . r_ij < 0.
struct Pair {
  Vec3 r_ij, v_i, v_j;
};
Pair approaching_pair(Rng& rng) {
  Pair p{unit_vector(rng) * d, gaussian_vector(rng, std::sqrt(1.0 / m)), gaussian_vector(rng, std::sqrt(1.0 / m))};
  if (dot(p.r_ij, p.v_i - p.v_j) > 0.0) p.r_ij = p.r_ij * -1.0;
  return p;
}

double kinetic(const Vec3& a, const Vec3& b) { return 0.5 * m * (dot(a, a) + dot(b, b)); }

constexpr int pairs = 10000;

TEST(CollisionRule, ConservesMomentumToRoundOff) {
  auto rng = make_rng(11, RngStream::velocities);
  double worst = 0.0;
  for (const double e : {1.0, 0.9, 0.5}) {
    for (int k = 0; k < pairs; ++k) {
      Pair p = approaching_pair(rng);
      const Vec3 before = p.v_i + p.v_j;
      collide(p.r_ij, p.v_i, p.v_j, m, e);
      const double scale = norm(p.v_i) + norm(p.v_j);
      worst = std::max(worst, norm(p.v_i + p.v_j - before) / scale);
    }
  }
  EXPECT_LT(worst, 4e-16);
  RecordProperty("worst_relative_momentum_change", ::testing::PrintToString(worst));
}

TEST(CollisionRule, ElasticConservesKineticEnergy) {
  auto rng = make_rng(12, RngStream::velocities);
  double worst = 0.0;
  for (int k = 0; k < pairs; ++k) {
    Pair p = approaching_pair(rng);
    const double before = kinetic(p.v_i, p.v_j);
    const CollisionOutcome out = collide(p.r_ij, p.v_i, p.v_j, m, 1.0);
    worst = std::max(worst, std::abs(kinetic(p.v_i, p.v_j) - before) / before);
    EXPECT_EQ(out.kinetic_change, 0.0);
  }
  EXPECT_LT(worst, 1e-14);
  RecordProperty("worst_relative_energy_change", ::testing::PrintToString(worst));
}

TEST(CollisionRule, NormalVelocityBecomesMinusETimesItselfTangentialKept) {
  auto rng = make_rng(13, RngStream::velocities);
  for (const double e : {0.5, 0.9}) {
    for (int k = 0; k < pairs; ++k) {
      Pair p = approaching_pair(rng);
      const Vec3 n = p.r_ij * (1.0 / norm(p.r_ij));
      const Vec3 dv = p.v_i - p.v_j;
      const double un = dot(dv, n);
      const Vec3 tangential = dv - n * un;
      const double before = kinetic(p.v_i, p.v_j);
      const CollisionOutcome out = collide(p.r_ij, p.v_i, p.v_j, m, e);
      const Vec3 dv_after = p.v_i - p.v_j;
      const double scale = norm(dv);
      ASSERT_NEAR(dot(dv_after, n), -e * un, 1e-14 * scale) << "e = " << e;
      const Vec3 tangential_after = dv_after - n * dot(dv_after, n);
      ASSERT_LT(norm(tangential_after - tangential), 1e-14 * scale) << "e = " << e;
      // The virial dp_i . r_ij of a repulsion, -(1 + e)/2 m (dv . r_ij).
      ASSERT_GT(out.virial, 0.0);
      ASSERT_NEAR(out.virial, -0.5 * (1.0 + e) * m * dot(dv, p.r_ij), 1e-13 * std::abs(out.virial));
      // The reported loss is the actual one, -(1 - e^2)/4 m un^2.
      ASSERT_LT(out.kinetic_change, 0.0);
      ASSERT_NEAR(out.kinetic_change, kinetic(p.v_i, p.v_j) - before, 1e-13 * before);
      ASSERT_NEAR(out.kinetic_change, -0.25 * (1.0 - e * e) * m * un * un, 1e-13 * before);
    }
  }
}

TEST(CollisionRule, ElasticBelowMakesASlowCollisionElastic) {
  const Vec3 r_ij{-d, 0.0, 0.0};  // i on the left of j
  // Normal speed 0.1 below elastic_below = 0.2: elastic although e = 0.5.
  Vec3 v_i{0.05, 0.3, 0.0};
  Vec3 v_j{-0.05, 0.0, -0.2};
  const double before = kinetic(v_i, v_j);
  const CollisionOutcome slow = collide(r_ij, v_i, v_j, m, 0.5, 0.2);
  EXPECT_NEAR(kinetic(v_i, v_j), before, 1e-15 * before);
  EXPECT_EQ(slow.kinetic_change, 0.0);
  EXPECT_NEAR(v_i.x - v_j.x, -0.1, 1e-15);
  // Normal speed 0.4 above it: inelastic with e = 0.5.
  Vec3 w_i{0.2, 0.0, 0.0};
  Vec3 w_j{-0.2, 0.0, 0.0};
  const CollisionOutcome fast = collide(r_ij, w_i, w_j, m, 0.5, 0.2);
  EXPECT_NEAR(w_i.x - w_j.x, -0.5 * 0.4, 1e-15);
  EXPECT_LT(fast.kinetic_change, 0.0);
  // elastic_below = 0 (the default) never makes a collision elastic.
  Vec3 u_i{0.05, 0.0, 0.0};
  Vec3 u_j{-0.05, 0.0, 0.0};
  collide(r_ij, u_i, u_j, m, 0.5);
  EXPECT_NEAR(u_i.x - u_j.x, -0.5 * 0.1, 1e-15);
}

TEST(ContactTime, HeadOnAndObliquePairsGiveTheAnalyticTime) {
  // dr = r_j - r_i, dv = v_j - v_i: j at distance 5 on the x axis, closing at speed 1.5.
  EXPECT_NEAR(contact_time({5.0, 0.0, 0.0}, {-1.5, 0.0, 0.0}, d * d), (5.0 - d) / 1.5, 1e-15);
  EXPECT_NEAR(contact_time({0.0, -7.0, 0.0}, {0.0, 0.5, 0.0}, d * d), (7.0 - d) / 0.5, 1e-14);
  // Impact parameter 1.2: contact when the x separation is sqrt(d^2 - 1.2^2) = 1.6.
  EXPECT_NEAR(contact_time({4.0, 1.2, 0.0}, {-2.0, 0.0, 0.0}, d * d), (4.0 - 1.6) / 2.0, 1e-14);
  // Random approaching pairs that meet: the separation at the contact time is d.
  auto rng = make_rng(14, RngStream::positions);
  int met = 0;
  for (int k = 0; k < pairs; ++k) {
    const Vec3 dr = unit_vector(rng) * (d + 3.0 * uniform01(rng));
    const Vec3 dv = gaussian_vector(rng, 1.0);
    const double t = contact_time(dr, dv, d * d);
    if (t == never) continue;
    ++met;
    ASSERT_GE(t, 0.0);
    ASSERT_NEAR(norm(dr + dv * t), d, 1e-12 * d);
    // Before contact they were apart: the first root, not the second.
    ASSERT_GT(norm(dr + dv * (0.999 * t)), d);
  }
  EXPECT_GT(met, pairs / 10);
}

TEST(ContactTime, RecedingGrazingAndOverlappingPairs) {
  // Receding (dv . dr > 0) and at rest relative to each other: never.
  EXPECT_EQ(contact_time({5.0, 0.0, 0.0}, {1.5, 0.0, 0.0}, d * d), never);
  EXPECT_EQ(contact_time({5.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, d * d), never);
  // Passing at right angles: never.
  EXPECT_EQ(contact_time({5.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, d * d), never);
  // A grazing miss: impact parameter just above d.
  EXPECT_EQ(contact_time({5.0, d * (1.0 + 1e-9), 0.0}, {-1.0, 0.0, 0.0}, d * d), never);
  EXPECT_EQ(contact_time({5.0, 0.0, 2.5}, {-1.0, 0.0, 0.0}, d * d), never);
  // Just inside the grazing limit they still meet.
  EXPECT_LT(contact_time({5.0, d * (1.0 - 1e-6), 0.0}, {-1.0, 0.0, 0.0}, d * d), never);
  // Overlapping by round-off and approaching: at once; receding: never.
  const double r = d * (1.0 - 4.0 * std::numeric_limits<double>::epsilon());
  EXPECT_EQ(contact_time({r, 0.0, 0.0}, {-1.0, 0.2, 0.0}, d * d), 0.0);
  EXPECT_EQ(contact_time({r, 0.0, 0.0}, {1.0, 0.2, 0.0}, d * d), never);
  // Exactly touching and approaching: at once.
  EXPECT_EQ(contact_time({0.0, 0.0, d}, {0.0, 0.0, -1.0}, d * d), 0.0);
}

// The calendar's earliest event against a linear scan; ties go to the lowest index.
std::size_t brute_force_next(const std::vector<double>& times) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < times.size(); ++i) {
    if (times[i] < times[best]) best = i;
  }
  return best;
}

TEST(EventCalendar, NextIsTheBruteForceMinimumOverRandomUpdates) {
  auto rng = make_rng(15, RngStream::driver);
  for (const std::size_t n : {std::size_t{1}, std::size_t{2}, std::size_t{7}, std::size_t{64}, std::size_t{1000}}) {
    EventCalendar<> tree(n);
    std::vector<double> times(n, std::numeric_limits<double>::infinity());
    EXPECT_EQ(tree.upcoming().time, never);
    for (int k = 0; k < 20000; ++k) {
      const auto i = static_cast<std::size_t>(rng(static_cast<std::uint32_t>(n)));
      // Coarse times make ties frequent; some events are `never`.
      const std::uint32_t draw = rng(40);
      const double t = draw == 0 ? never : static_cast<double>(draw) * 0.25;
      tree.set(i, t);
      times[i] = t;
      const std::size_t expected = brute_force_next(times);
      ASSERT_EQ(tree.upcoming().particle, expected) << "n = " << n << ", update " << k;
      ASSERT_EQ(tree.upcoming().time, times[expected]);
      ASSERT_EQ(tree.time(i), t);
    }
  }
}

TEST(EventCalendar, SetAllRebuildsEveryTime) {
  const std::size_t n = 37;
  EventCalendar<> tree(n);
  auto rng = make_rng(16, RngStream::driver);
  for (std::size_t i = 0; i < n; ++i) tree.set(i, uniform01(rng));
  for (int round = 0; round < 50; ++round) {
    std::vector<double> times(n);
    for (auto& t : times) t = std::floor(10.0 * uniform01(rng));
    tree.set_all(n, [&](std::size_t i) { return times[i]; });
    EXPECT_EQ(tree.upcoming().particle, brute_force_next(times));
    EXPECT_EQ(tree.upcoming().time, times[brute_force_next(times)]);
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(tree.time(i), times[i]);
    // Single updates after set_all still see every leaf.
    tree.set(tree.upcoming().particle, never);
    times[brute_force_next(times)] = never;
    EXPECT_EQ(tree.upcoming().particle, brute_force_next(times));
  }
  // set_all may read the old times: the scaling the engine does (1 + (t - 1) / 2).
  const double before = tree.time(5);
  tree.set_all(n, [&](std::size_t i) { return 1.0 + (tree.time(i) - 1.0) * 0.5; });
  EXPECT_EQ(tree.time(5), 1.0 + (before - 1.0) * 0.5);
}

// The payload set with a time is what payload() gives back, through later sets of other
// particles, a set_all of the times alone (which keeps the payloads) and one with both.
TEST(EventCalendar, KeepsEachParticlesPayloadWithItsTime) {
  const std::size_t n = 50;
  EventCalendar<std::uint64_t> calendar(n);
  auto rng = make_rng(18, RngStream::driver);
  std::vector<double> times(n);
  std::vector<std::uint64_t> payloads(n);
  for (int k = 0; k < 5000; ++k) {
    const auto i = static_cast<std::size_t>(rng(static_cast<std::uint32_t>(n)));
    times[i] = uniform01(rng);
    payloads[i] = rng();
    calendar.set(i, times[i], payloads[i]);
  }
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(calendar.payload(i), payloads[i]);
  calendar.set_all(n, [&](std::size_t i) { return 2.0 * calendar.time(i); });
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(calendar.payload(i), payloads[i]);
    ASSERT_EQ(calendar.time(i), 2.0 * times[i]);
  }
  calendar.set_all(
      n, [&](std::size_t i) { return times[i]; }, [&](std::size_t i) { return payloads[i] + i; });
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(calendar.payload(i), payloads[i] + i);
  EXPECT_EQ(calendar.upcoming().particle, brute_force_next(times));
}

// The engine's use: the earliest event is taken and its particle set again later, with
// a few other particles' events changed; times span many turns of the ring, the event
// rate changes a hundredfold (the width must follow), and some times are far ahead (the
// overflow).
TEST(EventCalendar, FollowsAnEngineLikeSequenceOverManyTurnsOfTheRing) {
  auto rng = make_rng(17, RngStream::driver);
  for (const std::size_t n : {std::size_t{3}, std::size_t{500}, std::size_t{5000}}) {
    EventCalendar<> calendar(n);
    std::vector<double> times(n);
    double now = 0.0;
    double scale = 1.0;
    const auto draw = [&] {
      const double u = uniform01(rng);
      return u < 0.01 ? now + 1e4 * scale : now - scale * std::log(1.0 - uniform01(rng));
    };
    for (std::size_t i = 0; i < n; ++i) calendar.set(i, times[i] = draw());
    for (int k = 0; k < 200000; ++k) {
      if (k == 100000) scale = 0.01;
      const std::size_t expected = brute_force_next(times);
      ASSERT_EQ(calendar.upcoming().particle, expected) << "n = " << n << ", event " << k;
      ASSERT_EQ(calendar.upcoming().time, times[expected]);
      now = times[expected];
      calendar.set(expected, times[expected] = draw());
      const auto other = static_cast<std::size_t>(rng(static_cast<std::uint32_t>(n)));
      calendar.set(other, times[other] = draw());
    }
  }
}

// Sets the event of each particle 0..n-1, in order, at the next time_of(), and returns
// the (time, particle) pairs in the order the calendar must give them.
template <class TimeOf>
std::vector<std::pair<double, std::size_t>> set_in_order(EventCalendar<>& calendar, std::size_t n, TimeOf time_of) {
  std::vector<std::pair<double, std::size_t>> order(n);
  for (std::size_t i = 0; i < n; ++i) {
    order[i] = {time_of(), i};
    calendar.set(i, order[i].first);
  }
  std::sort(order.begin(), order.end());
  return order;
}

// Large systems fill buckets with hundreds of entries, which are dealt into sub-buckets
// and put in order there: every event comes out in the order of (time, index), ties and
// times a hair apart included, against a full sort of the same entries.
TEST(EventCalendar, TakesLargeBucketsInTheOrderOfTimeThenIndex) {
  auto rng = make_rng(19, RngStream::driver);
  const std::size_t n = 40000;
  EventCalendar<> calendar(n);
  const auto order = set_in_order(calendar, n, [&] {
    const std::uint32_t kind = rng(3);
    const double coarse = 1.0 + 0.001 * static_cast<double>(rng(4000));  // many ties
    return kind == 0 ? coarse : kind == 1 ? std::nextafter(coarse, 10.0) : 1.0 + 4.0 * uniform01(rng);
  });
  for (std::size_t k = 0; k < n; ++k) {
    const auto next = calendar.upcoming();
    ASSERT_EQ(next.particle, order[k].second) << "event " << k;
    ASSERT_EQ(next.time, order[k].first);
    calendar.set(next.particle, never);
  }
  EXPECT_EQ(calendar.upcoming().time, never);
}

// The guess of the next events that the engine prefetches for: with no event set into
// the current bucket after its sort, the entries one and two further down the sorted run
// are the next two events, and the guess is there for most events.
TEST(EventCalendar, GuessesTheNextEventsFromTheSortedRun) {
  auto rng = make_rng(20, RngStream::driver);
  const std::size_t n = 40000;
  EventCalendar<> calendar(n);
  const auto order = set_in_order(calendar, n, [&] { return 1.0 + 4.0 * uniform01(rng); });
  std::size_t guessed = 0;
  for (std::size_t k = 0; k + 2 < n; ++k) {
    ASSERT_EQ(calendar.upcoming().particle, order[k].second);
    const std::size_t one = calendar.probable(1), two = calendar.probable(2);
    if (one < n) {
      ASSERT_EQ(one, order[k + 1].second) << "event " << k;
      ++guessed;
    }
    if (two < n) ASSERT_EQ(two, order[k + 2].second) << "event " << k;
    calendar.set(order[k].second, never);
  }
  EXPECT_GT(guessed, n * 9 / 10);
}

#if defined(__AVX2__)
TEST(SimdPack, TransposeTurnsFourRowsIntoFourColumns) {
  alignas(32) std::array<std::array<double, 4>, 4> rows{};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) rows[r][c] = 10.0 * r + c + 1.0;
  }
  simd::Pack x, y, z, w;
  simd::transpose(rows[0].data(), rows[1].data(), rows[2].data(), rows[3].data(), x, y, z, w);
  alignas(32) std::array<std::array<double, 4>, 4> columns{};
  simd::store(columns[0].data(), x);
  simd::store(columns[1].data(), y);
  simd::store(columns[2].data(), z);
  simd::store(columns[3].data(), w);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) EXPECT_EQ(columns[c][r], rows[r][c]) << "row " << r << ", column " << c;
  }
}
#endif

// A pack of pairs gives, lane by lane, the scalar contact time to the last bit (the
// engine predicts with packs; the masks and selects of simd.hpp stand in for branches).
TEST(SimdPack, PackedContactTimeEqualsTheScalarOneInEveryLane) {
  constexpr int w = simd::width;
  auto rng = make_rng(31, RngStream::positions);
  int met = 0, missed = 0;
  for (int k = 0; k < 2000; ++k) {
    alignas(32) std::array<std::array<double, w>, 6> in{};
    for (int l = 0; l < w; ++l) {
      const Vec3 dr = unit_vector(rng) * (d * (0.999 + 3.0 * uniform01(rng)));
      const Vec3 dv = gaussian_vector(rng, 1.0);
      in[0][l] = dr.x, in[1][l] = dr.y, in[2][l] = dr.z, in[3][l] = dv.x, in[4][l] = dv.y, in[5][l] = dv.z;
    }
    const simd::Pack packed = contact_time<simd::Pack>(
        simd::load(in[0].data()), simd::load(in[1].data()), simd::load(in[2].data()), simd::load(in[3].data()),
        simd::load(in[4].data()), simd::load(in[5].data()), simd::set1(d * d), simd::set1(never));
    alignas(32) std::array<double, w> times{};
    simd::store(times.data(), packed);
    for (int l = 0; l < w; ++l) {
      const double t = contact_time({in[0][l], in[1][l], in[2][l]}, {in[3][l], in[4][l], in[5][l]}, d * d);
      ASSERT_EQ(times[l], t) << "lane " << l;
      ++(t == never ? missed : met);
    }
  }
  EXPECT_GT(met, 2000 * w / 20);
  EXPECT_GT(missed, 2000 * w / 2);
}

}  // namespace
}  // namespace enskog
