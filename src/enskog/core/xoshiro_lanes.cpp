#include "enskog/core/xoshiro_lanes.hpp"

#include <sstream>

#include "enskog/core/error.hpp"
#include "enskog/core/vector_kernels.hpp"

namespace enskog {

XoshiroLanes make_xoshiro_lanes(std::uint64_t seed, RngStream stream) {
  XoshiroLanes lanes;
  for (std::size_t k = 0; k < xoshiro_lane_count; ++k) {
    Rng rng(seed, rng_lane_stream_id(stream, k));
    std::uint32_t any = 0;
    for (auto& word : lanes.s) any |= word[k] = rng();
    if (any == 0) lanes.s[0][k] = 1;
  }
  return lanes;
}

namespace {
inline std::uint32_t rotl(std::uint32_t x, int k) { return (x << k) | (x >> (32 - k)); }
}  // namespace

namespace {

[[gnu::always_inline]] inline void fill_lanes(XoshiroLanes& lanes, std::uint32_t* __restrict out, std::size_t count) {
  XoshiroLanes local = lanes;  // in registers, not written back after every draw
  auto& [s0, s1, s2, s3] = local.s;
  for (std::size_t b = 0; b < count; b += xoshiro_lane_count) {
    for (std::size_t k = 0; k < xoshiro_lane_count; ++k) {
      out[b + k] = rotl(s0[k] + s3[k], 7) + s0[k];
      const std::uint32_t t = s1[k] << 9;
      s2[k] ^= s0[k];
      s3[k] ^= s1[k];
      s1[k] ^= s2[k];
      s0[k] ^= s3[k];
      s2[k] ^= t;
      s3[k] = rotl(s3[k], 11);
    }
  }
  lanes = local;
}

void fill_baseline(XoshiroLanes& lanes, std::uint32_t* out, std::size_t count) { fill_lanes(lanes, out, count); }

#if ENSKOG_AVX512_KERNELS
ENSKOG_AVX512_256_KERNEL void fill_avx512_256(XoshiroLanes& lanes, std::uint32_t* out, std::size_t count) {
  fill_lanes(lanes, out, count);
}
// All sixteen lanes in one register per state word.
ENSKOG_AVX512_KERNEL void fill_avx512(XoshiroLanes& lanes, std::uint32_t* out, std::size_t count) {
  fill_lanes(lanes, out, count);
}
#endif

}  // namespace

void fill_random_bits(XoshiroLanes& lanes, std::uint32_t* out, std::size_t count) {
  if (count % xoshiro_lane_count != 0) throw Error("fill_random_bits: the count must be a multiple of the lanes");
#if ENSKOG_AVX512_KERNELS
  switch (vector_kernels()) {
    case VectorKernels::avx512:
      return fill_avx512(lanes, out, count);
    case VectorKernels::avx512_256:
      return fill_avx512_256(lanes, out, count);
    case VectorKernels::baseline:
      break;
  }
#endif
  fill_baseline(lanes, out, count);
}

std::string xoshiro_lanes_state(const XoshiroLanes& lanes) {
  std::ostringstream text;
  for (std::size_t k = 0; k < xoshiro_lane_count; ++k) {
    text << lanes.s[0][k] << ' ' << lanes.s[1][k] << ' ' << lanes.s[2][k] << ' ' << lanes.s[3][k] << '\n';
  }
  return text.str();
}

bool set_xoshiro_lanes_state(XoshiroLanes& lanes, const std::string& text) {
  std::istringstream lines(text);
  XoshiroLanes restored;
  for (std::size_t k = 0; k < xoshiro_lane_count; ++k) {
    std::string line;
    if (!std::getline(lines, line)) return false;
    std::istringstream words(line);
    std::uint32_t any = 0;
    for (auto& word : restored.s) {
      if (!(words >> word[k])) return false;
      any |= word[k];
    }
    std::string rest;
    if (any == 0 || (words >> rest)) return false;
  }
  std::string rest;
  if (std::getline(lines, rest)) return false;
  lanes = restored;
  return true;
}

}  // namespace enskog
