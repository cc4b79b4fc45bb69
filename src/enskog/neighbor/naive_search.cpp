#include "enskog/neighbor/naive_search.hpp"

#include <cmath>

#include "enskog/neighbor/periodic_shift.hpp"

namespace enskog {

void naive_pair_search(const System& system, double cutoff, const PairVisitor& visit) {
  const auto& p = system.particles;
  const double length = system.box.length();
  const double cutoff2 = cutoff * cutoff;
  const auto image = [length](double d) { return static_cast<int>(-std::nearbyint(d / length)); };
  const auto n = static_cast<std::uint32_t>(p.size());
  for (std::uint32_t i = 0; i < n; ++i) {
    for (std::uint32_t j = i + 1; j < n; ++j) {
      const double dx = p.x[i] - p.x[j];
      const double dy = p.y[i] - p.y[j];
      const double dz = p.z[i] - p.z[j];
      const int sx = image(dx);
      const int sy = image(dy);
      const int sz = image(dz);
      const double rx = dx + sx * length;
      const double ry = dy + sy * length;
      const double rz = dz + sz * length;
      if (rx * rx + ry * ry + rz * rz < cutoff2) visit(i, j, shift_code(sx, sy, sz));
    }
  }
}

}  // namespace enskog
