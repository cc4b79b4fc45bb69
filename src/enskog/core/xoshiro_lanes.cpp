#include "enskog/core/xoshiro_lanes.hpp"

#include <sstream>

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

using LaneState = std::array<std::uint32_t, 4>;

LaneState image(const XoshiroJump& jump, const LaneState& state) {
  LaneState out{};
  for (std::size_t b = 0; b < 128; ++b) {
    const std::uint32_t mask = 0U - ((state[b / 32] >> (b % 32)) & 1U);
    for (std::size_t w = 0; w < 4; ++w) out[w] ^= jump.column[b][w] & mask;
  }
  return out;
}

// a after b.
XoshiroJump product(const XoshiroJump& a, const XoshiroJump& b) {
  XoshiroJump c;
  for (std::size_t k = 0; k < 128; ++k) c.column[k] = image(a, b.column[k]);
  return c;
}

}  // namespace

XoshiroJump xoshiro_jump(std::uint64_t steps) {
  XoshiroJump result, power;  // the identity, and one step
  for (std::size_t b = 0; b < 128; ++b) {
    LaneState e{};
    e[b / 32] = 1U << (b % 32);
    result.column[b] = e;
    xoshiro_next(e[0], e[1], e[2], e[3]);
    power.column[b] = e;
  }
  for (; steps != 0; steps >>= 1U) {
    if ((steps & 1U) != 0) result = product(power, result);
    if (steps > 1) power = product(power, power);
  }
  return result;
}

void jump_lanes(const XoshiroJump& jump, XoshiroLanes& lanes) {
  XoshiroLanes out;
  // Bit b of each lane selects column b, for all sixteen lanes at once.
  for (std::size_t b = 0; b < 128; ++b) {
    for (std::size_t w = 0; w < 4; ++w) {
      const std::uint32_t column = jump.column[b][w];
#pragma omp simd
      for (std::size_t k = 0; k < xoshiro_lane_count; ++k) {
        out.s[w][k] ^= column & (0U - ((lanes.s[b / 32][k] >> (b % 32)) & 1U));
      }
    }
  }
  lanes = out;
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
