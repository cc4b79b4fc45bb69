// A few SIMD operations on packs of doubles, for the two hot loops of the event-driven
// engine (the collision prediction over a neighbour list and the centre scan of a list
// rebuild). The width follows the compile flags: 4 with AVX2, 2 with SSE2 (every
// x86-64), 1 (plain doubles) elsewhere. Both loops are written once against this.
#pragma once

#include <cstdint>

#if defined(__AVX2__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace enskog::simd {

#if defined(__AVX2__)
inline constexpr int width = 4;
using Pack = __m256d;
inline Pack set1(double v) { return _mm256_set1_pd(v); }
inline Pack load(const double* p) { return _mm256_loadu_pd(p); }
inline void store(double* p, Pack a) { _mm256_storeu_pd(p, a); }
inline Pack add(Pack a, Pack b) { return _mm256_add_pd(a, b); }
inline Pack sub(Pack a, Pack b) { return _mm256_sub_pd(a, b); }
inline Pack mul(Pack a, Pack b) { return _mm256_mul_pd(a, b); }
inline Pack div(Pack a, Pack b) { return _mm256_div_pd(a, b); }
inline Pack sqrt(Pack a) { return _mm256_sqrt_pd(a); }
inline Pack max(Pack a, Pack b) { return _mm256_max_pd(a, b); }
inline Pack less(Pack a, Pack b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
inline Pack at_most(Pack a, Pack b) { return _mm256_cmp_pd(a, b, _CMP_LE_OQ); }
inline Pack both(Pack a, Pack b) { return _mm256_and_pd(a, b); }
inline Pack either(Pack a, Pack b) { return _mm256_or_pd(a, b); }
// Lanes of `yes` where mask is set, else `no`.
inline Pack select(Pack mask, Pack yes, Pack no) { return _mm256_blendv_pd(no, yes, mask); }
inline unsigned bits(Pack mask) { return static_cast<unsigned>(_mm256_movemask_pd(mask)); }
inline Pack equal(Pack a, Pack b) { return _mm256_cmp_pd(a, b, _CMP_EQ_OQ); }
// The smallest lane (no NaN lanes).
inline double lowest(Pack a) {
  const Pack m = _mm256_min_pd(a, _mm256_permute_pd(a, 0x5));
  return _mm_cvtsd_f64(_mm_min_pd(_mm256_castpd256_pd128(m), _mm256_extractf128_pd(m, 1)));
}
// Rows r0..r3 of four doubles (x, y, z, w) each, as columns X, Y, Z, W.
inline void transpose(const double* r0, const double* r1, const double* r2, const double* r3, Pack& x, Pack& y, Pack& z,
                      Pack& w) {
  const Pack a = _mm256_load_pd(r0), b = _mm256_load_pd(r1), c = _mm256_load_pd(r2), d = _mm256_load_pd(r3);
  const Pack ab_lo = _mm256_unpacklo_pd(a, b), ab_hi = _mm256_unpackhi_pd(a, b);
  const Pack cd_lo = _mm256_unpacklo_pd(c, d), cd_hi = _mm256_unpackhi_pd(c, d);
  x = _mm256_permute2f128_pd(ab_lo, cd_lo, 0x20);
  y = _mm256_permute2f128_pd(ab_hi, cd_hi, 0x20);
  z = _mm256_permute2f128_pd(ab_lo, cd_lo, 0x31);
  w = _mm256_permute2f128_pd(ab_hi, cd_hi, 0x31);
}
#elif defined(__SSE2__)
inline constexpr int width = 2;
using Pack = __m128d;
inline Pack set1(double v) { return _mm_set1_pd(v); }
inline Pack load(const double* p) { return _mm_loadu_pd(p); }
inline void store(double* p, Pack a) { _mm_storeu_pd(p, a); }
inline Pack add(Pack a, Pack b) { return _mm_add_pd(a, b); }
inline Pack sub(Pack a, Pack b) { return _mm_sub_pd(a, b); }
inline Pack mul(Pack a, Pack b) { return _mm_mul_pd(a, b); }
inline Pack div(Pack a, Pack b) { return _mm_div_pd(a, b); }
inline Pack sqrt(Pack a) { return _mm_sqrt_pd(a); }
inline Pack max(Pack a, Pack b) { return _mm_max_pd(a, b); }
inline Pack less(Pack a, Pack b) { return _mm_cmplt_pd(a, b); }
inline Pack at_most(Pack a, Pack b) { return _mm_cmple_pd(a, b); }
inline Pack both(Pack a, Pack b) { return _mm_and_pd(a, b); }
inline Pack either(Pack a, Pack b) { return _mm_or_pd(a, b); }
inline Pack select(Pack mask, Pack yes, Pack no) { return _mm_or_pd(_mm_and_pd(mask, yes), _mm_andnot_pd(mask, no)); }
inline unsigned bits(Pack mask) { return static_cast<unsigned>(_mm_movemask_pd(mask)); }
inline Pack equal(Pack a, Pack b) { return _mm_cmpeq_pd(a, b); }
inline double lowest(Pack a) { return _mm_cvtsd_f64(_mm_min_sd(a, _mm_unpackhi_pd(a, a))); }
#else
inline constexpr int width = 1;
using Pack = double;
#endif

// The same operations on plain doubles (the scalar code paths, and the fallback).
inline double add(double a, double b) { return a + b; }
inline double sub(double a, double b) { return a - b; }
inline double mul(double a, double b) { return a * b; }
inline double div(double a, double b) { return a / b; }
inline double sqrt(double a) { return __builtin_sqrt(a); }
inline double max(double a, double b) { return a > b ? a : b; }
inline double less(double a, double b) { return a < b ? 1.0 : 0.0; }
inline double at_most(double a, double b) { return a <= b ? 1.0 : 0.0; }
inline double both(double a, double b) { return (a != 0.0 && b != 0.0) ? 1.0 : 0.0; }
inline double either(double a, double b) { return (a != 0.0 || b != 0.0) ? 1.0 : 0.0; }
inline double select(double mask, double yes, double no) { return mask != 0.0 ? yes : no; }
#if !defined(__SSE2__)
inline double set1(double v) { return v; }
inline double load(const double* p) { return *p; }
inline void store(double* p, double a) { *p = a; }
inline unsigned bits(double mask) { return mask != 0.0 ? 1U : 0U; }
inline double equal(double a, double b) { return a == b ? 1.0 : 0.0; }
inline double lowest(double a) { return a; }
#endif

// Nearest integer of |a| < 2^51 in round-to-nearest mode without SSE4.1: adding and
// subtracting 1.5 * 2^52 drops the fraction (the FPU rounds the sum).
template <class P>
P round(P a, P magic) {
  return sub(add(a, magic), magic);
}
inline constexpr double round_magic = 6755399441055744.0;

}  // namespace enskog::simd
