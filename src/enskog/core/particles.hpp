// The structure-of-arrays particle store: one array per component, so that the
// integrator and the pair loop stream through memory. Monodisperse spheres, so mass
// and radius are properties of the System, not of each particle.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "enskog/core/staggered_allocator.hpp"
#include "enskog/core/vec3.hpp"

namespace enskog {

// One component of every particle (StaggeredAllocator: each array at its own page offset).
using ParticleArray = std::vector<double, StaggeredAllocator<double>>;

struct Particles {
  ParticleArray x, y, z;          // positions (not necessarily wrapped between list builds)
  ParticleArray vx, vy, vz;       // velocities
  ParticleArray fx, fy, fz;       // forces of the last force evaluation
  std::vector<std::uint32_t> id;  // stable identity; the store may be reordered for locality

  explicit Particles(std::size_t n = 0) { resize(n); }

  void resize(std::size_t n) {
    for (auto* a : {&x, &y, &z, &vx, &vy, &vz, &fx, &fy, &fz}) a->assign(n, 0.0);
    id.resize(n);
    for (std::size_t i = 0; i < n; ++i) id[i] = static_cast<std::uint32_t>(i);
  }
  [[nodiscard]] std::size_t size() const { return x.size(); }

  [[nodiscard]] Vec3 position(std::size_t i) const { return {x[i], y[i], z[i]}; }
  [[nodiscard]] Vec3 velocity(std::size_t i) const { return {vx[i], vy[i], vz[i]}; }
  void set_position(std::size_t i, const Vec3& r) {
    x[i] = r.x;
    y[i] = r.y;
    z[i] = r.z;
  }
  void set_velocity(std::size_t i, const Vec3& v) {
    vx[i] = v.x;
    vy[i] = v.y;
    vz[i] = v.z;
  }
};

// Applies the permutation `order` (new index -> old index) to every array of the store.
void reorder_particles(Particles& p, const std::vector<std::uint32_t>& order, int threads = 1);
// The same with the caller's scratch (a double a particle), kept between calls: a fresh
// one costs its pages' first touch at every call.
void reorder_particles(Particles& p, const std::vector<std::uint32_t>& order, int threads,
                       std::vector<double>& scratch);
class TeamShare;
// The same by every thread of a team (core/parallel.hpp), each gathering and writing back
// its chunks, with the caller's scratch, sized to the store before the team starts: a
// double and an id a particle (ids is left holding the old ids). The team meets at its end.
void reorder_particles(Particles& p, const std::vector<std::uint32_t>& order, const TeamShare& team,
                       std::vector<double>& scratch, std::vector<std::uint32_t>& ids);

}  // namespace enskog
