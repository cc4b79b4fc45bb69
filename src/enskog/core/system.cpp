#include "enskog/core/system.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace enskog {

void reorder_particles(Particles& p, const std::vector<std::uint32_t>& order, int threads) {
  std::array<ParticleArray*, 9> arrays{&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.fx, &p.fy, &p.fz};
#pragma omp parallel for schedule(static, 1) num_threads(threads) if (threads > 1)
  for (std::size_t a = 0; a < arrays.size(); ++a) {
    // Written back in place: the arrays keep the page offsets they were given.
    std::vector<double> tmp(order.size());
    auto& array = *arrays[a];
    for (std::size_t k = 0; k < order.size(); ++k) tmp[k] = array[order[k]];
    std::copy(tmp.begin(), tmp.end(), array.begin());
  }
  std::vector<std::uint32_t> ids(p.size());
  for (std::size_t k = 0; k < order.size(); ++k) ids[k] = p.id[order[k]];
  p.id.swap(ids);
}

double kinetic_energy(const System& s) {
  const auto& p = s.particles;
  double sum = 0.0;
  if (s.box.sheared()) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double wx = p.vx[i] - s.box.streaming_velocity(p.y[i]);
      sum += wx * wx + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
    }
  } else {
    for (std::size_t i = 0; i < p.size(); ++i) sum += p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
  }
  return 0.5 * s.mass * sum;
}

void add_streaming_velocity(System& s, double sign) {
  auto& p = s.particles;
  for (std::size_t i = 0; i < p.size(); ++i) p.vx[i] += sign * s.box.streaming_velocity(p.y[i]);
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
  if (box.sheared()) {
    for (std::size_t i = begin; i < end; ++i) {
      const double crossings = box.periods(p.y[i]);  // +1: above the box
      p.x[i] -= crossings * box.shear_offset();
      p.vx[i] -= crossings * box.shear_velocity_jump();
    }
  }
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
