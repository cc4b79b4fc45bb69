#include "enskog/soft/soft_sphere_engine.hpp"

#include <algorithm>

namespace enskog {

SoftSphereEngine::SoftSphereEngine(System& system, const NormalContactLaw& law, const SoftEngineSettings& settings,
                                   Driver& driver)
    : system_(system),
      law_(law),
      settings_(settings),
      driver_(driver),
      neighbors_(law.range(), settings.skin, settings.sort_by_cell),
      forces_(settings.threads) {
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
  double worst = 0.0;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    p.vx[i] += h * p.fx[i];
    p.vy[i] += h * p.fy[i];
    p.vz[i] += h * p.fz[i];
    p.x[i] += dt * p.vx[i];
    p.y[i] += dt * p.vy[i];
    p.z[i] += dt * p.vz[i];
    const double dx = p.x[i] - x0[i];
    const double dy = p.y[i] - y0[i];
    const double dz = p.z[i] - z0[i];
    worst = std::max(worst, dx * dx + dy * dy + dz * dz);
  }
  max_displacement2_ = worst;
}

void SoftSphereEngine::update_neighbors_if_needed() {
  if (neighbors_.needs_rebuild(max_displacement2_)) neighbors_.build(system_);
}

void SoftSphereEngine::compute_forces() { pair_sums_ = forces_.compute(system_, neighbors_, law_); }

void SoftSphereEngine::half_kick() {
  auto& p = system_.particles;
  const double h = 0.5 * settings_.dt / system_.mass;
  double v2 = 0.0;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    p.vx[i] += h * p.fx[i];
    p.vy[i] += h * p.fy[i];
    p.vz[i] += h * p.fz[i];
    v2 += p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
  }
  kinetic_energy_ = 0.5 * system_.mass * v2;
}

void SoftSphereEngine::drive() { driver_.apply(system_, settings_.dt, kinetic_energy_); }

}  // namespace enskog
