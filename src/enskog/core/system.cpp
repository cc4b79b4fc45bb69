#include "enskog/core/system.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "enskog/core/parallel.hpp"

namespace enskog {

void reorder_particles(Particles& p, const std::vector<std::uint32_t>& order, int threads,
                       std::vector<double>& scratch) {
  const std::size_t n = order.size();
  const std::array<ParticleArray*, 9> arrays{&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.fx, &p.fy, &p.fz};
  const int chunks = std::max(threads, 1);
  scratch.resize(n);
  std::vector<std::uint32_t> ids(n);
  // One array at a time through one array's scratch, written back in place (the arrays
  // keep the page offsets they were given); each thread gathers and writes back the chunk
  // of the new store it drifts next, whose lines then start in its own core's cache.
  // `meet` is the team's barrier between the passes.
  const auto reorder = [&](int team, int me, auto&& meet) {
    for (ParticleArray* array : arrays) {
      for (int k = me; k < chunks; k += team) {
        const double* __restrict from = array->data();
        double* __restrict to = scratch.data();
        const std::uint32_t* __restrict new_to_old = order.data();
        const std::size_t end = chunk_edge(n, chunks, k + 1);
        for (std::size_t i = chunk_edge(n, chunks, k); i < end; ++i) to[i] = from[new_to_old[i]];
      }
      meet();
      for (int k = me; k < chunks; k += team) {
        const auto begin = static_cast<std::ptrdiff_t>(chunk_edge(n, chunks, k));
        const auto end = static_cast<std::ptrdiff_t>(chunk_edge(n, chunks, k + 1));
        std::copy(scratch.begin() + begin, scratch.begin() + end, array->begin() + begin);
      }
      meet();
    }
    for (int k = me; k < chunks; k += team) {
      const std::size_t end = chunk_edge(n, chunks, k + 1);
      for (std::size_t i = chunk_edge(n, chunks, k); i < end; ++i) ids[i] = p.id[order[i]];
    }
  };
  // One thread without an OpenMP region: a region of one still ends each barrier in a
  // futex wake, a system call (18 of them a list build).
  if (chunks == 1) {
    reorder(1, 0, [] {});
  } else {
#pragma omp parallel num_threads(chunks)
    {
      const auto [team, me] = team_place();
      reorder(team, me, [] {
#pragma omp barrier
      });
    }
  }
  p.id.swap(ids);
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
