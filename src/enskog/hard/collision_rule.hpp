// The hard-sphere collision kinematics, in one place: when two spheres on straight
// flights touch, and what a collision does to their velocities. The engine, the tests
// and any future measurement use only these two functions.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "enskog/core/vec3.hpp"
#include "enskog/hard/simd.hpp"

namespace enskog {

inline constexpr double never = std::numeric_limits<double>::infinity();

// Time from now until |dr + dv t| = diameter, for separation dr = r_j - r_i and relative
// velocity dv = v_j - v_i now; `never` if the pair does not meet. A pair that overlaps
// by round-off and approaches collides at once (0) instead of being lost. Solved in the
// cancellation-free form t = c / (-b + sqrt(b^2 - v^2 c)), and without branches: the
// engine evaluates it for packs of neighbours at once (P = simd::Pack), and whether a
// neighbour approaches is a coin toss that a branch predictor would lose.
//
// Growing spheres (Lubachevsky-Stillinger compression; Growing = true): the contact
// distance is sigma + g t, with growth_diameter = sigma g and growth2 = g^2; the gap
// then closes at b - sigma g, and a pair that approaches slower than it grows still
// meets.
template <class P, bool Growing = false>
P contact_time(P dx, P dy, P dz, P dvx, P dvy, P dvz, P diameter2, P never_value, P growth_diameter = P{},
               P growth2 = P{}) {
  using namespace simd;
  const P zero = sub(diameter2, diameter2);
  P b = add(add(mul(dx, dvx), mul(dy, dvy)), mul(dz, dvz));  // < 0: approaching
  const P c = sub(add(add(mul(dx, dx), mul(dy, dy)), mul(dz, dz)), diameter2);
  P v2 = add(add(mul(dvx, dvx), mul(dvy, dvy)), mul(dvz, dvz));
  if constexpr (Growing) {
    b = sub(b, growth_diameter);
    v2 = sub(v2, growth2);
  }
  const P disc = sub(mul(b, b), mul(v2, c));
  const P root = sqrt(max(disc, zero));
  const P t = div(max(c, zero), sub(root, b));
  if constexpr (Growing) {
    // Closing (b < 0): the first root as above, at once if already touching. Opening but
    // slower than the growth (v2 < 0): the gap reopens and closes again at the second
    // root (b + root) / -v2, written so that nothing cancels.
    const P closing = less(b, zero);
    const P touching = at_most(c, zero);
    const P t_close = select(touching, zero, t);
    const P t_open = div(add(b, root), sub(zero, v2));
    const P valid = either(both(closing, either(less(zero, disc), touching)), less(v2, zero));
    return select(valid, select(closing, t_close, t_open), never_value);
  } else {
    return select(both(less(b, zero), less(zero, disc)), t, never_value);
  }
}

inline double contact_time(const Vec3& dr, const Vec3& dv, double diameter2) {
  return contact_time<double>(dr.x, dr.y, dr.z, dv.x, dv.y, dv.z, diameter2, never);
}

// What one collision did, for the observers.
struct CollisionOutcome {
  double virial = 0.0;          // dp_i . r_ij (> 0 for the repulsion of a collision)
  double kinetic_change = 0.0;  // change of the pair's kinetic energy (<= 0)
};

// Collides spheres i and j of equal mass m in contact: r_ij = r_i - r_j, the normal
// relative velocity (v_i - v_j) . n becomes -e times itself, the tangential part is kept;
// momentum is conserved exactly. Below the normal speed elastic_below the collision is
// elastic (a guard against inelastic collapse; 0 turns it off).
//
// For spheres whose diameter grows at the rate g (Lubachevsky-Stillinger), the rule
// acts in the frame of the growing contact: the gap's rate of change b/|r| - g becomes
// -e times itself, so the pair separates faster than it grows.
inline CollisionOutcome collide(const Vec3& r_ij, Vec3& v_i, Vec3& v_j, double mass, double restitution,
                                double elastic_below = 0.0, double growth = 0.0) {
  const Vec3 dv = v_i - v_j;
  const double b = dot(r_ij, dv);  // < 0 when approaching
  const double r2 = dot(r_ij, r_ij);
  const double e = (b * b < elastic_below * elastic_below * r2) ? 1.0 : restitution;
  // Velocity change of i: -(1 + e)/2 (dv . n) n, using the actual |r_ij| so that the new
  // normal velocity is -e times the old one also for a pair that overlaps by round-off.
  const double closing = growth == 0.0 ? b : b - growth * std::sqrt(r2);
  const double s = -0.5 * (1.0 + e) * closing / r2;
  const Vec3 dv_i = r_ij * s;
  CollisionOutcome out;
  out.virial = mass * dot(dv_i, r_ij);
  if (growth == 0.0) {
    out.kinetic_change = -0.25 * mass * (1.0 - e * e) * b * b / r2;
  } else {
    out.kinetic_change =
        0.5 * mass * (dot(v_i + dv_i, v_i + dv_i) + dot(v_j - dv_i, v_j - dv_i) - dot(v_i, v_i) - dot(v_j, v_j));
  }
  v_i += dv_i;
  v_j -= dv_i;
  return out;
}

}  // namespace enskog
