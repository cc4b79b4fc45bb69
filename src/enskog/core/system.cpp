#include "enskog/core/system.hpp"

#include <cmath>
#include <numbers>

namespace enskog {

double kinetic_energy(const System& s) {
  const auto& p = s.particles;
  double sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) sum += p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
  return 0.5 * s.mass * sum;
}

double temperature(const System& s) {
  return s.size() == 0 ? 0.0 : 2.0 * kinetic_energy(s) / (3.0 * static_cast<double>(s.size()));
}

Vec3 total_momentum(const System& s) {
  const auto& p = s.particles;
  Vec3 sum;
  for (std::size_t i = 0; i < p.size(); ++i) sum += p.velocity(i);
  return sum * s.mass;
}

double System::packing_fraction() const {
  return static_cast<double>(size()) * std::numbers::pi / 6.0 * diameter * diameter * diameter / box.volume();
}

void wrap_positions(Particles& p, const Box& box, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    p.x[i] = box.wrap(p.x[i]);
    p.y[i] = box.wrap(p.y[i]);
    p.z[i] = box.wrap(p.z[i]);
  }
}

double box_length_for(std::size_t n, double phi, double diameter) {
  const double v_particle = std::numbers::pi / 6.0 * diameter * diameter * diameter;
  return std::cbrt(static_cast<double>(n) * v_particle / phi);
}

}  // namespace enskog
