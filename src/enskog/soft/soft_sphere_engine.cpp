#include "enskog/soft/soft_sphere_engine.hpp"

#include <algorithm>

#include "enskog/core/parallel.hpp"

namespace enskog {

SoftSphereEngine::SoftSphereEngine(System& system, const NormalContactLaw& law, const SoftEngineSettings& settings,
                                   Driver& driver)
    : system_(system),
      law_(law),
      settings_(settings),
      driver_(driver),
      neighbors_(law.range(), settings.skin, settings.sort_by_cell),
      forces_(settings.threads),
      chunk_sums_(static_cast<std::size_t>(std::max(settings.threads, 1)), 0.0),
      chunk_flags_(static_cast<std::size_t>(std::max(settings.threads, 1)), 0) {
  neighbors_.build(system_);
  compute_forces();
}

void SoftSphereEngine::step() {
  half_kick_and_drift();
  update_neighbors_if_needed();
  compute_forces();
  half_kick();
  drive();
  system_.time += settings_.dt;
  ++steps_;
}

void SoftSphereEngine::half_kick_and_drift() {
  auto& p = system_.particles;
  const double dt = settings_.dt;
  const double h = 0.5 * dt / system_.mass;
  const double* x0 = neighbors_.reference_x().data();
  const double* y0 = neighbors_.reference_y().data();
  const double* z0 = neighbors_.reference_z().data();
  // Only "did anyone move more than skin/2" matters; an integer flag keeps the loop
  // vectorisable where a running maximum would not be.
  const double limit2 = 0.25 * settings_.skin * settings_.skin;
  auto& moved_far = chunk_flags_;
  for_each_chunk(p.size(), settings_.threads, [&](std::size_t begin, std::size_t end, int k) {
    int flag = 0;
    for (std::size_t i = begin; i < end; ++i) {
      p.vx[i] += h * p.fx[i];
      p.vy[i] += h * p.fy[i];
      p.vz[i] += h * p.fz[i];
      p.x[i] += dt * p.vx[i];
      p.y[i] += dt * p.vy[i];
      p.z[i] += dt * p.vz[i];
      const double dx = p.x[i] - x0[i];
      const double dy = p.y[i] - y0[i];
      const double dz = p.z[i] - z0[i];
      flag |= static_cast<int>(dx * dx + dy * dy + dz * dz > limit2);
    }
    moved_far[static_cast<std::size_t>(k)] = flag;
  });
  needs_rebuild_ = false;
  for (const int f : moved_far) needs_rebuild_ = needs_rebuild_ || f != 0;
}

void SoftSphereEngine::update_neighbors_if_needed() {
  if (needs_rebuild_) neighbors_.build(system_);
}

void SoftSphereEngine::compute_forces() { pair_sums_ = forces_.compute(system_, neighbors_, law_); }

void SoftSphereEngine::half_kick() {
  auto& p = system_.particles;
  const double h = 0.5 * settings_.dt / system_.mass;
  auto& v2 = chunk_sums_;
  for_each_chunk(p.size(), settings_.threads, [&](std::size_t begin, std::size_t end, int k) {
    double sum = 0.0;
    for (std::size_t i = begin; i < end; ++i) {
      p.vx[i] += h * p.fx[i];
      p.vy[i] += h * p.fy[i];
      p.vz[i] += h * p.fz[i];
      sum += p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
    }
    v2[static_cast<std::size_t>(k)] = sum;
  });
  double total = 0.0;
  for (const double s : v2) total += s;  // chunk order: independent of scheduling
  kinetic_energy_ = 0.5 * system_.mass * total;
}

void SoftSphereEngine::drive() { driver_.apply(system_, settings_.dt, kinetic_energy_); }

}  // namespace enskog
