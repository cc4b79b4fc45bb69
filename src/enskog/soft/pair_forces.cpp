#include "enskog/soft/pair_forces.hpp"

#include <algorithm>
#include <array>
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

void PairForces::pack_positions(const System& system) {
  const auto& p = system.particles;
  const std::size_t n = p.size();
  packed_.resize(4 * n);
  float* out = packed_.data();
#pragma omp parallel for schedule(static) num_threads(threads_) if (threads_ > 1)
  for (std::size_t i = 0; i < n; ++i) {
    out[4 * i] = static_cast<float>(p.x[i]);
    out[4 * i + 1] = static_cast<float>(p.y[i]);
    out[4 * i + 2] = static_cast<float>(p.z[i]);
    out[4 * i + 3] = 0.0F;
  }
}

void PairForces::find_pairs_in_range(const System& system, const VerletList& list, double range) {
  const auto& p = system.particles;
  const std::size_t n = p.size();
  pack_positions(system);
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
  const double length = system.box.length();
  std::array<float, 3 * 27> shifts{};
  for (std::uint32_t c = 0; c < 27; ++c) {
    const Vec3 s = shift_table(length)[c];
    shifts[3 * c] = static_cast<float>(s.x);
    shifts[3 * c + 1] = static_cast<float>(s.y);
    shifts[3 * c + 2] = static_cast<float>(s.z);
  }
  // Float coordinates err by about L * 2^-24 each; the margin covers that many times.
  const double margin = std::max(1e-3, 64.0 * length * 0x1.0p-24);
  const auto range2 = static_cast<float>((range + margin) * (range + margin));
  const float* pos = packed_.data();
  const auto search = [&](std::size_t k) {
    auto& found = in_range_[k];
    found.clear();
    for (std::size_t i = row_split_[k]; i < row_split_[k + 1]; ++i) {
      const float xi = pos[4 * i];
      const float yi = pos[4 * i + 1];
      const float zi = pos[4 * i + 2];
      for (const std::uint32_t entry : list.neighbors_of(i)) {
        const std::uint32_t j = entry >> VerletList::shift_bits;
        const float* s = &shifts[3 * (entry & VerletList::shift_mask)];
        const float dx = xi - pos[4 * j] + s[0];
        const float dy = yi - pos[4 * j + 1] + s[1];
        const float dz = zi - pos[4 * j + 2] + s[2];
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

namespace {

// The contact law on one listed pair, accumulated into the forces and the sums; the
// only place where a pair's force is evaluated. Returns without effect for a pair
// outside the range.
inline void add_pair(Particles& p, const std::array<Vec3, 27>& shifts, const NormalContactLaw& law, double range2,
                     std::uint32_t i, std::uint32_t entry, PairSums& sums) {
  const std::uint32_t j = entry >> VerletList::shift_bits;
  const Vec3& s = shifts[entry & VerletList::shift_mask];
  const double dx = p.x[i] - p.x[j] + s.x;
  const double dy = p.y[i] - p.y[j] + s.y;
  const double dz = p.z[i] - p.z[j] + s.z;
  const double r2 = dx * dx + dy * dy + dz * dz;
  if (r2 >= range2) return;
  const double r = std::sqrt(r2);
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

}  // namespace

PairSums PairForces::compute(System& system, const VerletList& list, const NormalContactLaw& law) {
  auto& p = system.particles;
  const auto shifts = shift_table(system.box.length());
  const double range2 = law.range() * law.range();
  PairSums sums;
  if (threads_ == 1) {
    // One thread: a single fused pass over the list costs fewer instructions.
    std::fill(p.fx.begin(), p.fx.end(), 0.0);
    std::fill(p.fy.begin(), p.fy.end(), 0.0);
    std::fill(p.fz.begin(), p.fz.end(), 0.0);
    for (std::uint32_t i = 0; i < p.size(); ++i) {
      for (const std::uint32_t entry : list.neighbors_of(i)) add_pair(p, shifts, law, range2, i, entry, sums);
    }
    return sums;
  }
  find_pairs_in_range(system, list, law.range());
  std::fill(p.fx.begin(), p.fx.end(), 0.0);
  std::fill(p.fy.begin(), p.fy.end(), 0.0);
  std::fill(p.fz.begin(), p.fz.end(), 0.0);
  for (const auto& found : in_range_) {
    for (const InRange pair : found) add_pair(p, shifts, law, range2, pair.i, pair.entry, sums);
  }
  return sums;
}

}  // namespace enskog
