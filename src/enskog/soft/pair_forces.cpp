#include "enskog/soft/pair_forces.hpp"

#include <algorithm>
#include <cmath>

#include "enskog/neighbor/periodic_shift.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace enskog {

namespace {

// Rows [begin, end) of the list; forces of the j side go to (gx, gy, gz), which are
// the store's own arrays for one thread and a private buffer for the others.
PairSums pair_loop(const System& system, const VerletList& list, const NormalContactLaw& law,
                   std::size_t begin, std::size_t end, double* fx, double* fy, double* fz) {
  const auto& p = system.particles;
  const auto shifts = shift_table(system.box.length());
  const double range2 = law.range() * law.range();
  PairSums sums;
  for (std::size_t i = begin; i < end; ++i) {
    const double xi = p.x[i];
    const double yi = p.y[i];
    const double zi = p.z[i];
    double fxi = 0.0;
    double fyi = 0.0;
    double fzi = 0.0;
    for (const std::uint32_t entry : list.neighbors_of(i)) {
      const std::uint32_t j = entry >> VerletList::shift_bits;
      const Vec3& s = shifts[entry & VerletList::shift_mask];
      const double dx = xi - p.x[j] + s.x;
      const double dy = yi - p.y[j] + s.y;
      const double dz = zi - p.z[j] + s.z;
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= range2) continue;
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
      fxi += scale * dx;
      fyi += scale * dy;
      fzi += scale * dz;
      fx[j] -= scale * dx;
      fy[j] -= scale * dy;
      fz[j] -= scale * dz;
    }
    fx[i] += fxi;
    fy[i] += fyi;
    fz[i] += fzi;
  }
  return sums;
}

void add(PairSums& total, const PairSums& part) {
  total.virial_contact += part.virial_contact;
  total.virial_cohesive += part.virial_cohesive;
  total.potential += part.potential;
  total.max_overlap = std::max(total.max_overlap, part.max_overlap);
  total.contacts += part.contacts;
}

}  // namespace

PairForces::PairForces(int threads) : threads_(std::max(threads, 1)) {
#ifndef _OPENMP
  threads_ = 1;  // built without OpenMP: the threaded path would leave rows unvisited
#endif
}

PairSums PairForces::compute(System& system, const VerletList& list, const NormalContactLaw& law) {
  auto& p = system.particles;
  const std::size_t n = p.size();
  std::fill(p.fx.begin(), p.fx.end(), 0.0);
  std::fill(p.fy.begin(), p.fy.end(), 0.0);
  std::fill(p.fz.begin(), p.fz.end(), 0.0);
  if (threads_ == 1) return pair_loop(system, list, law, 0, n, p.fx.data(), p.fy.data(), p.fz.data());

  const auto t = static_cast<std::size_t>(threads_);
  buffers_.resize(t);
  std::vector<PairSums> partial(t);
  // Equal shares of pairs, not of rows, balance the threads.
  std::vector<std::size_t> row_begin(t + 1, n);
  row_begin[0] = 0;
  {
    const std::size_t per_thread = list.pair_count() / t + 1;
    std::size_t next = 1;
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < n && next < t; ++i) {
      pairs += list.neighbors_of(i).size();
      if (pairs >= next * per_thread) row_begin[next++] = i + 1;
    }
  }
#pragma omp parallel num_threads(threads_)
  {
#ifdef _OPENMP
    const auto k = static_cast<std::size_t>(omp_get_thread_num());
#else
    const std::size_t k = 0;
#endif
    if (k < t) {
      auto& buf = buffers_[k];
      buf.assign(3 * n, 0.0);
      partial[k] = pair_loop(system, list, law, row_begin[k], row_begin[k + 1], buf.data(), buf.data() + n,
                             buf.data() + 2 * n);
    }
#pragma omp barrier
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      double sx = 0.0;
      double sy = 0.0;
      double sz = 0.0;
      for (std::size_t b = 0; b < t; ++b) {
        sx += buffers_[b][i];
        sy += buffers_[b][n + i];
        sz += buffers_[b][2 * n + i];
      }
      p.fx[i] = sx;
      p.fy[i] = sy;
      p.fz[i] = sz;
    }
  }
  PairSums total;
  for (const auto& part : partial) add(total, part);
  return total;
}

}  // namespace enskog
