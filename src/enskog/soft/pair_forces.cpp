#include "enskog/soft/pair_forces.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "enskog/core/parallel.hpp"
#include "enskog/neighbor/periodic_shift.hpp"

namespace enskog {

namespace {

void add(PairSums& total, const PairSums& part) {
  total.virial_contact += part.virial_contact;
  total.virial_cohesive += part.virial_cohesive;
  total.stress_contact += part.stress_contact;
  total.stress_cohesive += part.stress_cohesive;
  total.dissipation += part.dissipation;
  total.potential += part.potential;
  total.max_overlap = std::max(total.max_overlap, part.max_overlap);
  total.contacts += part.contacts;
  total.kicked_speed2 += part.kicked_speed2;
}

double kicked_speed2_of(const Particles& p, std::size_t i, double kick) {
  const double a = p.vx[i] + kick * p.fx[i];
  const double b = p.vy[i] + kick * p.fy[i];
  const double c = p.vz[i] + kick * p.fz[i];
  return a * a + b * b + c * c;
}

// f + a b, rounded once where the target has a fast fused multiply-add (the build's
// -march on x86-64, most other 64-bit CPUs): every pair's force is added so, whether its
// partner is in the block or deferred, instead of as the compiler would contract each
// expression (which depends on the code around it).
inline double add_product(double f, double a, double b) {
#if defined(__FP_FAST_FMA)
  return std::fma(a, b, f);
#else
  return f + a * b;
#endif
}

// Out of the loop, so that its code and the registers it needs stay out of the loop's way.
[[gnu::noinline, gnu::cold]] void defer(std::vector<DeferredForce>& deferred, std::uint32_t j, double scale, double dx,
                                        double dy, double dz) {
  deferred.push_back({j, scale, dx, dy, dz});
}

// Rows [begin, end) of the list's first `bands` bands (the others hold no pair in range),
// walked as one flat run of pairs: a loop over rows pays for every row's branch, which is
// most of the time of a dilute gas (under one pair a row). A plain function with its
// parameters by value: in a closure over references, every force store could alias a
// captured double and the compiler would reload them all in the inner loop. Stress: also
// the stress tensors, the dissipated power and the potential energy, which only sampled
// steps need (the stress costs 10 % of the loop, the potential a division and two
// branches a pair in a cohesive gas). Each pair's force goes straight to f[i] and f[j] (a
// running sum per row would cost a branch at every change of row, which in a band comes
// every pair or two). The order of additions is that of the band view whatever `bands`
// is, so leaving out bands out of reach changes no bit. Defers: whether a partner may lie
// in a later block; the last block's loop then has no branch for it, nor the code of a
// deferral (its registers spilled: a dense cohesive gas ran 1.2 times faster without).
template <bool Stress, bool Defers>
PairSums pair_block(Particles& p, const VerletList& list, const std::size_t bands, const NormalContactLaw law,
                    const std::array<Vec3, 27> shifts, const std::array<double, 27> vx_shifts, const double range2,
                    const double kick, const std::size_t begin, const std::size_t end, const bool forces_zeroed,
                    std::vector<DeferredForce>& deferred) {
  double* __restrict fx = p.fx.data();
  double* __restrict fy = p.fy.data();
  double* __restrict fz = p.fz.data();
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict z = p.z.data();
  const double* __restrict vx = p.vx.data();
  const double* __restrict vy = p.vy.data();
  const double* __restrict vz = p.vz.data();
  const std::uint32_t* __restrict entries = list.band_entries().data();
  const std::uint32_t* __restrict owners = list.band_owners().data();
  if (!forces_zeroed) {
    std::fill(fx + begin, fx + end, 0.0);
    std::fill(fy + begin, fy + end, 0.0);
    std::fill(fz + begin, fz + end, 0.0);
  }
  deferred.clear();
  PairSums sums;
  // With one block the bands' runs are contiguous: one loop.
  const bool whole = begin == 0 && end == list.size();
  for (std::size_t b = 0; b < bands; b = whole ? bands : b + 1) {
    const std::size_t first = list.band_begin(b, begin);
    const std::size_t last = whole ? list.band_begin(bands - 1, end) : list.band_begin(b, end);
    for (std::size_t k = first; k < last; ++k) {
      const std::uint32_t i = owners[k];
      const std::uint32_t j = entries[k] >> VerletList::shift_bits;
      const std::uint32_t code = entries[k] & VerletList::shift_mask;
      const Vec3& s = shifts[code];
      const double dx = x[i] - x[j] + s.x;
      const double dy = y[i] - y[j] + s.y;
      const double dz = z[i] - z[j] + s.z;
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= range2) continue;
      const double r = std::sqrt(r2);
      const double inv_r = 1.0 / r;
      const PairForce f = law.evaluate(r, [&] {  // through a sliding boundary the image moves at s_y G L
        return ((vx[i] - vx[j] + vx_shifts[code]) * dx + (vy[i] - vy[j]) * dy + (vz[i] - vz[j]) * dz) * inv_r;
      });
      const double overlap = law.diameter - r;
      if (overlap > 0.0) {
        ++sums.contacts;
        sums.max_overlap = std::max(sums.max_overlap, overlap);
        if constexpr (Stress) {
          sums.stress_contact.add_outer(f.contact * inv_r, dx, dy, dz);
          sums.dissipation += f.dissipation;
        }
      }
      sums.virial_contact += f.contact * r;
      sums.virial_cohesive += f.cohesive * r;
      if constexpr (Stress) sums.stress_cohesive.add_outer(f.cohesive * inv_r, dx, dy, dz);
      if constexpr (Stress) sums.potential += law.potential(r);
      const double scale = (f.contact + f.cohesive) * inv_r;
      fx[i] = add_product(fx[i], scale, dx);
      fy[i] = add_product(fy[i], scale, dy);
      fz[i] = add_product(fz[i], scale, dz);
      if (!Defers || j < end) {  // j > i always (half list): in this block or a later one
        fx[j] = add_product(fx[j], -scale, dx);
        fy[j] = add_product(fy[j], -scale, dy);
        fz[j] = add_product(fz[j], -scale, dz);
      } else {
        defer(deferred, j, scale, dx, dy, dz);
      }
    }
  }
  // |v + kick F|^2 once the block's forces are done, in a loop of its own that sums in
  // vector lanes (a serial chain of additions was 7 % of a dilute gas's run).
  double speed2 = 0.0;
#pragma omp simd reduction(+ : speed2)
  for (std::size_t i = begin; i < end; ++i) {
    const double ax = vx[i] + kick * fx[i];
    const double ay = vy[i] + kick * fy[i];
    const double az = vz[i] + kick * fz[i];
    speed2 += ax * ax + ay * ay + az * az;
  }
  sums.kicked_speed2 = speed2;
  return sums;
}

}  // namespace

PairForces::PairForces(int threads) : threads_(std::max(threads, 1)) {
#ifndef _OPENMP
  threads_ = 1;
#endif
  deferred_.resize(static_cast<std::size_t>(threads_));
  partial_.resize(static_cast<std::size_t>(threads_));
}

PairSums PairForces::compute(System& system, const VerletList& list, const NormalContactLaw& law, double kick,
                             bool with_stress, std::size_t bands, bool forces_zeroed) {
  prepare(system, list, law, kick, with_stress, forces_zeroed);
  // One block defers nothing: its second pass finds no entries.
  for_each_chunk_then(
      system.particles.size(), threads_, [&](std::size_t, std::size_t, int k) { pairs(k, bands); },
      [&](std::size_t, std::size_t, int k) { deferred(k); });
  return sum();
}

void PairForces::prepare(System& system, const VerletList& list, const NormalContactLaw& law, double kick,
                         bool with_stress, bool forces_zeroed) {
  job_.system = &system;
  job_.list = &list;
  job_.law = &law;
  job_.kick = kick;
  job_.with_stress = with_stress;
  job_.forces_zeroed = forces_zeroed;
  job_.shifts = shift_table(system.box);
  job_.vx_shifts = velocity_shift_table(system.box);
  job_.range2 = law.range() * law.range();
  if (edges_.empty() || list.generation() != edges_generation_ || edges_.back() != system.particles.size()) {
    cut_blocks();
  }
}

void PairForces::cut_blocks() {
  const VerletList& list = *job_.list;
  const std::size_t n = job_.system->particles.size();
  edges_.assign(static_cast<std::size_t>(threads_) + 1, n);
  edges_[0] = 0;
  edges_generation_ = list.generation();
  const auto equal_cuts = [&] {
    for (int k = 1; k < threads_; ++k) edges_[static_cast<std::size_t>(k)] = chunk_edge(n, threads_, k);
  };
  if (threads_ == 1 || list.size() != n) {
    equal_cuts();
    return;
  }
  // Each row's work, its pairs in later equal blocks weighted, and the cuts where the
  // running sum passes each thread's share. The later pairs are the list's own count where
  // it was built in the same chunks, else counted here by a pass over the list (which took
  // 136-160 us at N = 32 000 on two threads, on every build). The works are whole numbers,
  // so the blocks' totals add up exactly.
  std::vector<double>& work = row_work_;
  work.resize(n);
  std::vector<double> block_work(static_cast<std::size_t>(threads_), 0.0);
  const bool counted = list.chunks() == threads_;
  for_each_chunk(n, threads_, [&](std::size_t begin, std::size_t end, int k) {
    double block_total = 0.0;
    for (std::size_t i = begin; i < end; ++i) {
      const auto row = list.neighbors_of(i);
      std::size_t later = 0;
      if (counted) {
        later = list.later_partners(i);
      } else {
        for (const std::uint32_t e : row) later += (e >> VerletList::shift_bits) >= end ? 1U : 0U;
      }
      work[i] = static_cast<double>(row.size()) + (cross_pair_weight - 1.0) * static_cast<double>(later);
      block_total += work[i];
    }
    block_work[static_cast<std::size_t>(k)] = block_total;
  });
  double total = 0.0;
  for (const double w : block_work) total += w;
  if (!(total > 0.0)) {  // no pairs: the rows' own work is all there is
    equal_cuts();
    return;
  }
  double sum = 0.0;
  std::size_t i = 0;
  for (int k = 1; k < threads_; ++k) {
    const double share = total * static_cast<double>(k) / static_cast<double>(threads_);
    while (i < n && sum + work[i] <= share) sum += work[i++];
    edges_[static_cast<std::size_t>(k)] = i;
  }
}

void PairForces::pairs(int chunk, std::size_t bands) {
  const auto k = static_cast<std::size_t>(chunk);
  const Job& j = job_;
  const std::size_t begin = block_begin(chunk);
  const std::size_t end = block_begin(chunk + 1);
  // The last block (and a lone one) has no later block to defer to.
  const bool defers = end < j.system->particles.size();
  const auto run = [&]<bool Stress, bool Defers>() {
    return pair_block<Stress, Defers>(j.system->particles, *j.list, bands, *j.law, j.shifts, j.vx_shifts, j.range2,
                                      j.kick, begin, end, j.forces_zeroed, deferred_[k]);
  };
  partial_[k] = j.with_stress ? (defers ? run.operator()<true, true>() : run.operator()<true, false>())
                              : (defers ? run.operator()<false, true>() : run.operator()<false, false>());
}

// Each owner adds the forces deferred to its block, in thread order, and corrects the
// kinetic-energy sum for the changed forces.
void PairForces::deferred(int chunk) {
  Particles& p = job_.system->particles;
  const double kick = job_.kick;
  const std::size_t begin = block_begin(chunk);
  const std::size_t end = block_begin(chunk + 1);
  double& speed2 = partial_[static_cast<std::size_t>(chunk)].kicked_speed2;
  // Only an earlier block defers (j > i): the later buffers may still be filling.
  for (std::size_t k = 0; k < static_cast<std::size_t>(chunk); ++k) {
    for (const DeferredForce& d : deferred_[k]) {
      if (d.j < begin || d.j >= end) continue;
      speed2 -= kicked_speed2_of(p, d.j, kick);
      p.fx[d.j] = add_product(p.fx[d.j], -d.scale, d.dx);
      p.fy[d.j] = add_product(p.fy[d.j], -d.scale, d.dy);
      p.fz[d.j] = add_product(p.fz[d.j], -d.scale, d.dz);
      speed2 += kicked_speed2_of(p, d.j, kick);
    }
  }
}

PairSums PairForces::sum() const {
  PairSums total;
  for (const auto& part : partial_) add(total, part);
  return total;
}

}  // namespace enskog
