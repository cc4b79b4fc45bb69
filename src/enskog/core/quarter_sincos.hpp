// sin t and cos t in single precision for |t| <= pi/4 by their Taylor series to t^9 and
// t^10 (the next terms are below 2e-9, under a float's rounding), with no branch and no
// call, so that a loop over many angles vectorises eight at a time; libm's sinf and cosf
// would not unless built with -ffast-math.
#pragma once

#include <array>
#include <cstddef>

namespace enskog {

struct SinCosF {
  float sin, cos;
};

namespace detail {
// c[0] x^(N-1) + ... + c[N-1], by Horner's rule.
template <std::size_t N>
constexpr float horner(float x, const std::array<float, N>& c) {
  float p = c[0];
  for (std::size_t k = 1; k < N; ++k) p = p * x + c[k];
  return p;
}
// sin t = t + t^3 S(t^2), cos t = 1 - t^2 C(t^2).
inline constexpr std::array<float, 4> sin_series = {1.0F / 362880.0F, -1.0F / 5040.0F, 1.0F / 120.0F, -1.0F / 6.0F};
inline constexpr std::array<float, 5> cos_series = {1.0F / 3628800.0F, -1.0F / 40320.0F, 1.0F / 720.0F, -1.0F / 24.0F,
                                                    0.5F};
}  // namespace detail

inline SinCosF quarter_sincos(float t) {
  const float t2 = t * t;
  return {t + detail::horner(t2, detail::sin_series) * t2 * t, 1.0F - detail::horner(t2, detail::cos_series) * t2};
}

}  // namespace enskog
