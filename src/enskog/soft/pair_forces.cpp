#include "enskog/soft/pair_forces.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <cmath>

#include "enskog/core/parallel.hpp"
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

void PairForces::zero_forces(Particles& p) const {
  std::fill(p.fx.begin(), p.fx.end(), 0.0);
  std::fill(p.fy.begin(), p.fy.end(), 0.0);
  std::fill(p.fz.begin(), p.fz.end(), 0.0);
}

void PairForces::split_rows(const VerletList& list) {
  // Shares of equal pair counts, recomputed only when the list was rebuilt.
  if (split_for_build_ == list.builds() && row_split_.size() == static_cast<std::size_t>(threads_) + 1) return;
  const std::size_t n = list.size();
  const auto t = static_cast<std::size_t>(threads_);
  row_split_.assign(t + 1, n);
  row_split_[0] = 0;
  const std::size_t share = list.pair_count() / t + 1;
  std::size_t next = 1;
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < n && next < t; ++i) {
    pairs += list.neighbors_of(i).size();
    if (pairs >= next * share) row_split_[next++] = i + 1;
  }
  split_for_build_ = list.builds();
}

void PairForces::find_pairs_in_range(const System& system, const VerletList& list, double range) {
  const auto& p = system.particles;
  split_rows(list);
  const auto shifts = shift_table(system.box.length());
  const double range2 = range * range;
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict z = p.z.data();
#pragma omp parallel for schedule(static, 1) num_threads(threads_)
  for (int k = 0; k < threads_; ++k) {
    auto& found = in_range_[static_cast<std::size_t>(k)];
    found.clear();
    for (std::size_t i = row_split_[static_cast<std::size_t>(k)]; i < row_split_[static_cast<std::size_t>(k) + 1]; ++i) {
      const double xi = x[i];
      const double yi = y[i];
      const double zi = z[i];
      for (const std::uint32_t entry : list.neighbors_of(i)) {
        const std::uint32_t j = entry >> VerletList::shift_bits;
        const Vec3& s = shifts[entry & VerletList::shift_mask];
        const double dx = xi - x[j] + s.x;
        const double dy = yi - y[j] + s.y;
        const double dz = zi - z[j] + s.z;
        if (dx * dx + dy * dy + dz * dz < range2) found.push_back({static_cast<std::uint32_t>(i), entry});
      }
    }
  }
}

namespace {

// The contact law on one listed pair, accumulated into the forces and the sums; the
// only place where a pair's force is evaluated. A pair outside the range is skipped.
// With threads, each owns a block of particles and writes only their forces: a pair
// across two blocks is evaluated by both owners, and its sums counted by the owner of i.
inline void add_pair(Particles& p, const std::array<Vec3, 27>& shifts, const NormalContactLaw& law, double range2,
                     std::uint32_t i, std::uint32_t entry, bool own_i, bool own_j, PairSums& sums) {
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
  const double scale = (f.contact + f.cohesive) * inv_r;
  if (own_i) {
    const double overlap = law.diameter - r;
    if (overlap > 0.0) {
      ++sums.contacts;
      sums.max_overlap = std::max(sums.max_overlap, overlap);
    }
    sums.virial_contact += f.contact * r;
    sums.virial_cohesive += f.cohesive * r;
    sums.potential += law.potential(r);
    p.fx[i] += scale * dx;
    p.fy[i] += scale * dy;
    p.fz[i] += scale * dz;
  }
  if (own_j) {
    p.fx[j] -= scale * dx;
    p.fy[j] -= scale * dy;
    p.fz[j] -= scale * dz;
  }
}

void add(PairSums& total, const PairSums& part) {
  total.virial_contact += part.virial_contact;
  total.virial_cohesive += part.virial_cohesive;
  total.potential += part.potential;
  total.max_overlap = std::max(total.max_overlap, part.max_overlap);
  total.contacts += part.contacts;
}

}  // namespace

PairSums PairForces::compute(System& system, const VerletList& list, const NormalContactLaw& law) {
  auto& p = system.particles;
  const auto shifts = shift_table(system.box.length());
  const double range2 = law.range() * law.range();
  if (threads_ == 1) {
    // One thread: a single fused pass over the list costs fewer instructions.
    PairSums sums;
    zero_forces(p);
    for (std::uint32_t i = 0; i < p.size(); ++i) {
      for (const std::uint32_t entry : list.neighbors_of(i)) add_pair(p, shifts, law, range2, i, entry, true, true, sums);
    }
    return sums;
  }
  find_pairs_in_range(system, list, law.range());
  // Each thread zeroes and accumulates the forces of its own block (the integrator's
  // chunks, so the arrays stay in that thread's cache), visiting the pairs in list
  // order: a particle's force is summed in the same order as on one thread.
  std::vector<PairSums> partial(static_cast<std::size_t>(threads_));
  for_each_chunk(p.size(), threads_, [&](std::size_t begin, std::size_t end, int k) {
    for (std::size_t i = begin; i < end; ++i) {
      p.fx[i] = 0.0;
      p.fy[i] = 0.0;
      p.fz[i] = 0.0;
    }
    PairSums sums;
    for (const auto& found : in_range_) {
      for (const InRange pair : found) {
        const std::uint32_t j = pair.entry >> VerletList::shift_bits;
        const bool own_i = pair.i >= begin && pair.i < end;
        const bool own_j = j >= begin && j < end;
        if (own_i || own_j) add_pair(p, shifts, law, range2, pair.i, pair.entry, own_i, own_j, sums);
      }
    }
    partial[static_cast<std::size_t>(k)] = sums;
  });
  PairSums total;
  for (const auto& part : partial) add(total, part);  // thread order: deterministic
  return total;
}

}  // namespace enskog
