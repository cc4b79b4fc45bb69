// Linear spring-dashpot normal contact (eq 15, Cundall & Strack): F = K delta - eta v_n
// along the line of centres, positive when repulsive. Users give the restitution e;
// the damping eta and the collision time follow from it, so a binary collision ends
// with exactly -e times its normal approach velocity (when the tensile dashpot force
// is not clamped).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace enskog {

struct SpringDashpot {
  double stiffness = 0.0;  // K
  double damping = 0.0;    // eta
  bool clamp_tensile = false;

  // eta = 2 sqrt(m_eff K) (-ln e) / sqrt(pi^2 + ln^2 e)
  static SpringDashpot from_restitution(double stiffness, double restitution, double reduced_mass,
                                        bool clamp_tensile = false) {
    const double le = std::log(restitution);
    const double eta =
        2.0 * std::sqrt(reduced_mass * stiffness) * (-le) / std::sqrt(std::numbers::pi * std::numbers::pi + le * le);
    return {stiffness, eta, clamp_tensile};
  }

  // t_c = pi / sqrt(K/m_eff - eta^2 / (4 m_eff^2)), the duration of a binary contact.
  [[nodiscard]] double collision_time(double reduced_mass) const {
    const double w2 = stiffness / reduced_mass - damping * damping / (4.0 * reduced_mass * reduced_mass);
    return std::numbers::pi / std::sqrt(w2);
  }

  // overlap > 0; normal_velocity = (v_i - v_j) . n with n from j to i (negative on approach).
  [[nodiscard]] double force(double overlap, double normal_velocity) const {
    const double f = stiffness * overlap - damping * normal_velocity;
    return clamp_tensile ? std::max(f, 0.0) : f;
  }
  [[nodiscard]] double potential(double overlap) const { return 0.5 * stiffness * overlap * overlap; }
};

}  // namespace enskog
