#include "enskog/init/random_packing.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "enskog/core/error.hpp"
#include "enskog/neighbor/periodic_shift.hpp"
#include "enskog/neighbor/verlet_list.hpp"

namespace enskog {

namespace {

// Moves overlapping pairs apart until none overlaps at `diameter` (within tolerance).
// Returns false if it did not converge within max_sweeps.
bool relax_overlaps(System& system, double diameter, double tolerance, int max_sweeps) {
  auto& p = system.particles;
  const std::size_t n = p.size();
  const double skin = 0.2 * diameter;
  VerletList list(diameter, skin, /*sort_by_cell=*/false);
  std::vector<double> dx(n);
  std::vector<double> dy(n);
  std::vector<double> dz(n);
  const auto shifts = shift_table(system.box.length());
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    if (list.needs_rebuild(system)) list.build(system);
    std::fill(dx.begin(), dx.end(), 0.0);
    std::fill(dy.begin(), dy.end(), 0.0);
    std::fill(dz.begin(), dz.end(), 0.0);
    double worst = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      for (const std::uint32_t e : list.neighbors_of(i)) {
        const std::uint32_t j = e >> VerletList::shift_bits;
        const Vec3& s = shifts[e & VerletList::shift_mask];
        const double rx = p.x[i] - p.x[j] + s.x;
        const double ry = p.y[i] - p.y[j] + s.y;
        const double rz = p.z[i] - p.z[j] + s.z;
        const double r2 = rx * rx + ry * ry + rz * rz;
        if (r2 >= diameter * diameter) continue;
        const double r = std::sqrt(r2);
        const double overlap = diameter - r;
        worst = std::max(worst, overlap);
        // Each partner moves by a little more than half the overlap, so that the pair
        // separates even when its neighbours push back.
        const double push = 0.55 * overlap / std::max(r, 1e-12 * diameter);
        dx[i] += push * rx;
        dy[i] += push * ry;
        dz[i] += push * rz;
        dx[j] -= push * rx;
        dy[j] -= push * ry;
        dz[j] -= push * rz;
      }
    }
    if (worst <= tolerance) return true;
    for (std::size_t i = 0; i < n; ++i) {
      p.x[i] += dx[i];
      p.y[i] += dy[i];
      p.z[i] += dz[i];
    }
  }
  return false;
}

}  // namespace

void compress_random_packing(System& system, Rng& rng) {
  const double target = system.packing_fraction();
  if (target > max_random_packing_fraction + 1e-12) {
    throw Error("system.phi", std::to_string(target), "a random start allows phi up to 0.60");
  }
  auto& p = system.particles;
  const double length = system.box.length();
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.set_position(i, {uniform01(rng) * length, uniform01(rng) * length, uniform01(rng) * length});
  }
  const double final_diameter = system.diameter * 1.001;
  // Grow from phi = 0.05 (or the target, if lower) in steps of 2% in diameter.
  double d = std::min(final_diameter, system.diameter * std::cbrt(0.05 / target));
  while (true) {
    const bool last = d >= final_diameter;
    // The last stage only needs overlaps below 1e-4 of the inflated diameter: that still
    // leaves a gap of more than 8e-4 d at the true diameter.
    const bool converged = relax_overlaps(system, d, last ? 1e-4 * d : 0.01 * d, last ? 200000 : 20000);
    if (last) {
      if (!converged)
        throw Error("system.phi", std::to_string(target),
                    "random packing did not converge; use phi <= 0.60 or init = \"fcc\"");
      break;
    }
    d = std::min(final_diameter, d * 1.02);
  }
  wrap_positions(system);
}

}  // namespace enskog
