// The event-driven engine's predictions: a particle's earliest collision over its
// neighbour list, four neighbours (a SIMD pack) at a time, or its shell exit if that
// comes first; one particle alone, or the two of a collision in one loop.
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "enskog/hard/collision_rule.hpp"
#include "enskog/hard/hard_sphere_engine.hpp"
#include "enskog/hard/simd.hpp"

namespace enskog {

namespace {

// Time until a particle at p from its shell centre, moving at v, is `radius2` away from
// it (p inside: exactly one positive root).
double shell_exit_time(const Vec3& p, const Vec3& v, double radius2) {
  const double a = dot(v, v);
  if (a <= 0.0) return never;
  const double b = dot(p, v);
  const double c = dot(p, p) - radius2;  // <= 0
  const double root = std::sqrt(std::max(0.0, b * b - a * c));
  return b >= 0.0 ? -c / (b + root) : (root - b) / a;
}

// Positions (x, y, z, t) and velocities of the bodies in one pack, lane by lane.
struct PackedBodies {
  simd::Pack x, y, z, t, vx, vy, vz;
};

template <class Body>
PackedBodies gather(const Body* const* b) {
  PackedBodies p;
#if defined(__AVX2__)
  simd::transpose(&b[0]->x, &b[1]->x, &b[2]->x, &b[3]->x, p.x, p.y, p.z, p.t);
  simd::Pack unused;
  simd::transpose(&b[0]->vx, &b[1]->vx, &b[2]->vx, &b[3]->vx, p.vx, p.vy, p.vz, unused);
#elif defined(__SSE2__)
  const auto pair = [&](const double* a0, const double* a1, simd::Pack& lo, simd::Pack& hi) {
    const simd::Pack u = _mm_load_pd(a0), v = _mm_load_pd(a1);
    lo = _mm_unpacklo_pd(u, v);
    hi = _mm_unpackhi_pd(u, v);
  };
  pair(&b[0]->x, &b[1]->x, p.x, p.y);
  pair(&b[0]->z, &b[1]->z, p.z, p.t);
  pair(&b[0]->vx, &b[1]->vx, p.vx, p.vy);
  simd::Pack unused;
  pair(&b[0]->vz, &b[1]->vz, p.vz, unused);
#else
  p = PackedBodies{b[0]->x, b[0]->y, b[0]->z, b[0]->t, b[0]->vx, b[0]->vy, b[0]->vz};
#endif
  return p;
}

}  // namespace

// One prediction's scan of its neighbour list, a pack at a time: i's state now, and per
// lane the earliest collision so far and its list position (-1: none yet).
template <bool Growing, bool Sheared, class Index>
struct HardSphereEngine::ListScan {
  using Pack = simd::Pack;
  const Index* list;
  std::uint32_t count;
  Pack xi, yi, zi, vxi, vyi, vzi;
  Pack best, best_at, at;

  // Pads the last pack with the body that never collides (lists keep `width` spare slots).
  ListScan(const Body& bi, Index* row, std::uint32_t n, std::size_t padding) : list(row), count(n) {
    using namespace simd;
    for (int l = 0; l < width; ++l) row[count + static_cast<std::uint32_t>(l)] = static_cast<Index>(padding);
    xi = set1(bi.x), yi = set1(bi.y), zi = set1(bi.z);
    vxi = set1(bi.vx), vyi = set1(bi.vy), vzi = set1(bi.vz);
    best = set1(never);
    best_at = set1(-1.0);
    alignas(32) double lane_positions[width];
    for (int l = 0; l < width; ++l) lane_positions[l] = l;
    at = load(lane_positions);
  }

  // The pack of list entries from k.
  void scan(std::uint32_t k, const Body* bodies, const PackConstants& c) {
    using namespace simd;
    const Body* pack[width];
    for (int l = 0; l < width; ++l) pack[l] = bodies + list[k + static_cast<std::uint32_t>(l)];
    const PackedBodies b = gather(pack);
    const Pack dt = sub(c.now, b.t);
    Pack dx = sub(add(b.x, mul(b.vx, dt)), xi);
    Pack dy = sub(add(b.y, mul(b.vy, dt)), yi);
    Pack dz = sub(add(b.z, mul(b.vz, dt)), zi);
    Pack dvx = sub(b.vx, vxi);
    if constexpr (Sheared) {
      // The image one period in y away sits offset further along x and moves at +G L.
      const Pack periods = round(mul(dy, c.inv_length), c.magic);
      dy = sub(dy, mul(c.length, periods));
      dx = sub(dx, mul(c.offset, periods));
      dvx = sub(dvx, mul(c.jump, periods));
    } else {
      dy = sub(dy, mul(c.length, round(mul(dy, c.inv_length), c.magic)));
    }
    dx = sub(dx, mul(c.length, round(mul(dx, c.inv_length), c.magic)));
    dz = sub(dz, mul(c.length, round(mul(dz, c.inv_length), c.magic)));
    const Pack t = contact_time<Pack, Growing>(dx, dy, dz, dvx, sub(b.vy, vyi), sub(b.vz, vzi), c.d2, c.infinite,
                                               c.growth_diameter, c.growth2);
    const Pack earlier = less(t, best);
    best = select(earlier, t, best);
    best_at = select(earlier, at, best_at);
    at = add(at, set1(width));
  }

  // The earliest collision over the lanes (ties: the earlier list position) and its
  // partner, without branches (which lane wins is a coin toss).
  [[nodiscard]] double earliest(std::int32_t& partner) const {
    using namespace simd;
    const double time = lowest(best);
    const double where = lowest(select(equal(best, set1(time)), best_at, set1(never)));
    const auto entry = static_cast<std::int32_t>(list[static_cast<int>(std::max(where, 0.0))]);
    partner = where < 0.0 ? shell_exit : entry;
    return time;
  }
};

template <bool Sheared>
HardSphereEngine::PackConstants HardSphereEngine::pack_constants() const {
  using namespace simd;
  const double sigma = diameter();
  return PackConstants{set1(now_),
                       set1(length_),
                       set1(inv_length_),
                       set1(sigma * sigma),
                       set1(never),
                       set1(round_magic),
                       set1(sigma * growth_),
                       set1(growth_ * growth_),
                       set1(Sheared ? shear_offset() : 0.0),
                       set1(jump_)};
}

template <bool Growing, bool Sheared, class Lists>
void HardSphereEngine::predict_pack(std::uint32_t i, Lists& lists) {
  using Index = std::remove_reference_t<decltype(*lists.row(0))>;
  Body& bi = bodies_[i];
  move_to_now(bi);
  const PackConstants c = pack_constants<Sheared>();
  ListScan<Growing, Sheared, Index> scan(bi, lists.row(i), lists.count(i), n_);
  for (std::uint32_t k = 0; k < scan.count; k += simd::width) scan.scan(k, bodies_.data(), c);
  file_prediction(i, scan);
}

// Two predictions in one loop (the pair of a collision): their packs alternate, so that
// the two chains of loads, square roots and divisions overlap. The same events as
// predict(i) then predict(j).
template <bool Growing, bool Sheared, class Lists>
void HardSphereEngine::predict_two(std::uint32_t i, std::uint32_t j, Lists& lists) {
  using Index = std::remove_reference_t<decltype(*lists.row(0))>;
  move_to_now(bodies_[i]);
  move_to_now(bodies_[j]);
  const PackConstants c = pack_constants<Sheared>();
  ListScan<Growing, Sheared, Index> a(bodies_[i], lists.row(i), lists.count(i), n_);
  ListScan<Growing, Sheared, Index> b(bodies_[j], lists.row(j), lists.count(j), n_);
  const Body* bodies = bodies_.data();
  const std::uint32_t both = std::min(a.count, b.count);
  std::uint32_t k = 0;
  for (; k < both; k += simd::width) {
    a.scan(k, bodies, c);
    b.scan(k, bodies, c);
  }
  for (std::uint32_t rest = k; rest < a.count; rest += simd::width) a.scan(rest, bodies, c);
  for (std::uint32_t rest = k; rest < b.count; rest += simd::width) b.scan(rest, bodies, c);
  file_prediction(i, a);
  file_prediction(j, b);
}

template <class Scan>
void HardSphereEngine::file_prediction(std::uint32_t i, const Scan& scan) {
  const Body& bi = bodies_[i];
  std::int32_t partner = shell_exit;
  double time = scan.earliest(partner);
  // The shell exit (first on a tie) where it may come first: the distance from the
  // centre is convex in time, so a particle still inside its shell at the collision has
  // not left it before. Worked out always and chosen without a branch, since whether it
  // comes first is hard to predict.
  const Vec3 from_centre{bi.x - centres_[i].x, bi.y - centres_[i].y, bi.z - centres_[i].z};
  const Vec3 velocity{bi.vx, bi.vy, bi.vz};
  const Vec3 at_collision = from_centre + velocity * time;
  const bool may_exit = !(time < never) || !(dot(at_collision, at_collision) < half_skin2_);
  const double exit = shell_exit_time(from_centre, velocity, half_skin2_);
  const bool exits = may_exit && exit <= time;
  time = exits ? exit : time;
  partner = exits ? shell_exit : partner;
  calendar_.set(i, now_ + time, Event{partner, partner >= 0 ? bodies_[static_cast<std::size_t>(partner)].count : 0U});
}

// The variants the engine calls (growing, sheared, neither) at both list entry widths.
#define ENSKOG_PREDICTIONS(Growing, Sheared, Index)                                                     \
  template void HardSphereEngine::predict_pack<Growing, Sheared>(std::uint32_t, NeighborLists<Index>&); \
  template void HardSphereEngine::predict_two<Growing, Sheared>(std::uint32_t, std::uint32_t, NeighborLists<Index>&);
ENSKOG_PREDICTIONS(true, false, std::uint16_t)
ENSKOG_PREDICTIONS(false, true, std::uint16_t)
ENSKOG_PREDICTIONS(false, false, std::uint16_t)
ENSKOG_PREDICTIONS(true, false, std::uint32_t)
ENSKOG_PREDICTIONS(false, true, std::uint32_t)
ENSKOG_PREDICTIONS(false, false, std::uint32_t)
#undef ENSKOG_PREDICTIONS

}  // namespace enskog
