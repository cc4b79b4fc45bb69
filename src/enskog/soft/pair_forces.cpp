#include "enskog/soft/pair_forces.hpp"

#include <algorithm>
#include <cmath>

#include "enskog/neighbor/periodic_shift.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace enskog {

PairForces::PairForces(int threads) : threads_(std::max(threads, 1)) {
#ifndef _OPENMP
  threads_ = 1;
#endif
  in_range_.resize(static_cast<std::size_t>(threads_));
}

void PairForces::find_pairs_in_range(const System& system, const VerletList& list, double range) {
  const auto& p = system.particles;
  const std::size_t n = p.size();
  const auto t = static_cast<std::size_t>(threads_);
  // Rows split into shares of equal pair counts.
  row_split_.assign(t + 1, n);
  row_split_[0] = 0;
  if (t > 1) {
    const std::size_t share = list.pair_count() / t + 1;
    std::size_t next = 1;
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < n && next < t; ++i) {
      pairs += list.neighbors_of(i).size();
      if (pairs >= next * share) row_split_[next++] = i + 1;
    }
  }
  const auto shifts = shift_table(system.box.length());
  const double range2 = range * range;
  const auto search = [&](std::size_t k) {
    auto& found = in_range_[k];
    found.clear();
    for (std::size_t i = row_split_[k]; i < row_split_[k + 1]; ++i) {
      const double xi = p.x[i];
      const double yi = p.y[i];
      const double zi = p.z[i];
      for (const std::uint32_t entry : list.neighbors_of(i)) {
        const std::uint32_t j = entry >> VerletList::shift_bits;
        const Vec3& s = shifts[entry & VerletList::shift_mask];
        const double dx = xi - p.x[j] + s.x;
        const double dy = yi - p.y[j] + s.y;
        const double dz = zi - p.z[j] + s.z;
        if (dx * dx + dy * dy + dz * dz < range2) found.push_back({static_cast<std::uint32_t>(i), entry});
      }
    }
  };
  if (t == 1) {
    search(0);
    return;
  }
#pragma omp parallel for schedule(static, 1) num_threads(threads_)
  for (std::size_t k = 0; k < t; ++k) search(k);
}

PairSums PairForces::compute(System& system, const VerletList& list, const NormalContactLaw& law) {
  auto& p = system.particles;
  find_pairs_in_range(system, list, law.range());
  std::fill(p.fx.begin(), p.fx.end(), 0.0);
  std::fill(p.fy.begin(), p.fy.end(), 0.0);
  std::fill(p.fz.begin(), p.fz.end(), 0.0);
  const auto shifts = shift_table(system.box.length());
  PairSums sums;
  for (const auto& found : in_range_) {
    for (const InRange pair : found) {
      const std::uint32_t i = pair.i;
      const std::uint32_t j = pair.entry >> VerletList::shift_bits;
      const Vec3& s = shifts[pair.entry & VerletList::shift_mask];
      const double dx = p.x[i] - p.x[j] + s.x;
      const double dy = p.y[i] - p.y[j] + s.y;
      const double dz = p.z[i] - p.z[j] + s.z;
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double inv_r = 1.0 / r;
      const PairForce f = law.evaluate(r, [&] {
        return ((p.vx[i] - p.vx[j]) * dx + (p.vy[i] - p.vy[j]) * dy + (p.vz[i] - p.vz[j]) * dz) * inv_r;
      });
      const double overlap = law.diameter - r;
      if (overlap > 0.0) {
        ++sums.contacts;
        sums.max_overlap = std::max(sums.max_overlap, overlap);
      }
      sums.virial_contact += f.contact * r;
      sums.virial_cohesive += f.cohesive * r;
      sums.potential += law.potential(r);
      const double scale = (f.contact + f.cohesive) * inv_r;
      p.fx[i] += scale * dx;
      p.fy[i] += scale * dy;
      p.fz[i] += scale * dz;
      p.fx[j] -= scale * dx;
      p.fy[j] -= scale * dy;
      p.fz[j] -= scale * dz;
    }
  }
  return sums;
}

}  // namespace enskog
