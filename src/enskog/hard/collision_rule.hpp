// The hard-sphere collision kinematics, in one place: when two spheres on straight
// flights touch, and what a collision does to their velocities. The engine, the tests
// and any future measurement use only these two functions.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "enskog/core/vec3.hpp"

namespace enskog {

inline constexpr double never = std::numeric_limits<double>::infinity();

// Time from now until |dr + dv t| = diameter, for separation dr = r_j - r_i and relative
// velocity dv = v_j - v_i now; `never` if the pair does not meet. A pair that overlaps
// by round-off and approaches collides at once (0) instead of being lost. Solved in the
// cancellation-free form t = c / (-b + sqrt(b^2 - v^2 c)), and without branches: the
// engine calls this for every neighbour in turn, and whether a neighbour approaches is a
// coin toss that a branch predictor loses.
inline double contact_time(const Vec3& dr, const Vec3& dv, double diameter2) {
  const double b = dot(dr, dv);  // < 0: approaching
  const double c = dot(dr, dr) - diameter2;
  const double disc = b * b - dot(dv, dv) * c;
  const double t = std::max(c, 0.0) / (std::sqrt(std::max(disc, 0.0)) - b);
  return (b < 0.0 && disc > 0.0) ? t : never;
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
inline CollisionOutcome collide(const Vec3& r_ij, Vec3& v_i, Vec3& v_j, double mass, double restitution,
                                double elastic_below = 0.0) {
  const Vec3 dv = v_i - v_j;
  const double b = dot(r_ij, dv);  // < 0 when approaching
  const double r2 = dot(r_ij, r_ij);
  const double e = (b * b < elastic_below * elastic_below * r2) ? 1.0 : restitution;
  // Velocity change of i: -(1 + e)/2 (dv . n) n, using the actual |r_ij| so that the new
  // normal velocity is -e times the old one also for a pair that overlaps by round-off.
  const double s = -0.5 * (1.0 + e) * b / r2;
  const Vec3 dv_i = r_ij * s;
  v_i += dv_i;
  v_j -= dv_i;
  CollisionOutcome out;
  out.virial = mass * dot(dv_i, r_ij);
  out.kinetic_change = -0.25 * mass * (1.0 - e * e) * b * b / r2;
  return out;
}

}  // namespace enskog
