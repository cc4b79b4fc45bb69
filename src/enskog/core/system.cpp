#include "enskog/core/system.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "enskog/core/error.hpp"
#include "enskog/core/parallel.hpp"

namespace enskog {

void reorder_particles(Particles& p, const std::vector<std::uint32_t>& order, const TeamShare& team,
                       std::vector<double>& scratch, std::vector<std::uint32_t>& ids) {
  const std::size_t n = order.size();
  const std::array<ParticleArray*, 9> arrays{&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.fx, &p.fy, &p.fz};
  if (scratch.size() < n || ids.size() < n) throw Error("reorder_particles: scratch smaller than the store");
  // One array at a time through one array's scratch, written back in place (the arrays
  // keep the page offsets they were given); each thread gathers and writes back the chunk
  // of the new store it drifts next, whose lines then start in its own core's cache.
  for (ParticleArray* array : arrays) {
    team.for_my_chunks(n, [&](std::size_t begin, std::size_t end, int /*k*/) {
      const double* __restrict from = array->data();
      double* __restrict to = scratch.data();
      const std::uint32_t* __restrict new_to_old = order.data();
      for (std::size_t i = begin; i < end; ++i) to[i] = from[new_to_old[i]];
    });
    team.meet();
    team.for_my_chunks(n, [&](std::size_t begin, std::size_t end, int /*k*/) {
      std::copy(scratch.begin() + static_cast<std::ptrdiff_t>(begin),
                scratch.begin() + static_cast<std::ptrdiff_t>(end),
                array->begin() + static_cast<std::ptrdiff_t>(begin));
    });
    team.meet();
  }
  team.for_my_chunks(n, [&](std::size_t begin, std::size_t end, int /*k*/) {
    for (std::size_t i = begin; i < end; ++i) ids[i] = p.id[order[i]];
  });
  team.meet();
  if (team.leads()) {
    ids.resize(n);
    p.id.swap(ids);
  }
  team.meet();
}

void reorder_particles(Particles& p, const std::vector<std::uint32_t>& order, int threads,
                       std::vector<double>& scratch) {
  scratch.resize(order.size());
  std::vector<std::uint32_t> ids(order.size());
  with_team(std::max(threads, 1), [&](const TeamShare& team) { reorder_particles(p, order, team, scratch, ids); });
}

void reorder_particles(Particles& p, const std::vector<std::uint32_t>& order, int threads) {
  std::vector<double> scratch;
  reorder_particles(p, order, threads, scratch);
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
