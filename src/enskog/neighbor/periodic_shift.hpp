// Pairs found across the periodic boundary carry a shift code 0..26 that names the
// image offset (s_x, s_y, s_z) in {-1, 0, 1}^3: r_ij = r_i - r_j + s L. It stays valid
// between neighbour-list builds because positions are only wrapped at a build.
#pragma once

#include <array>
#include <cstdint>

#include "enskog/core/vec3.hpp"

namespace enskog {

constexpr std::uint32_t shift_code(int sx, int sy, int sz) {
  return static_cast<std::uint32_t>((sx + 1) + 3 * (sy + 1) + 9 * (sz + 1));
}
inline constexpr std::uint32_t no_shift = shift_code(0, 0, 0);

inline std::array<Vec3, 27> shift_table(double box_length) {
  std::array<Vec3, 27> table{};
  for (int sz = -1; sz <= 1; ++sz)
    for (int sy = -1; sy <= 1; ++sy)
      for (int sx = -1; sx <= 1; ++sx)
        table[shift_code(sx, sy, sz)] = Vec3{sx * box_length, sy * box_length, sz * box_length};
  return table;
}

}  // namespace enskog
