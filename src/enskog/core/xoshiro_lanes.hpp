// Random bits in bulk from sixteen xoshiro128++ generators (Blackman & Vigna, ACM Trans.
// Math. Softw. 47, 36 (2021)) stepped side by side. A step of xoshiro128++ is adds,
// shifts, rotations and xors of 32-bit words, so the compiler keeps the states in vector
// registers and draws eight or sixteen words at once (256- or 512-bit vectors), inside
// the loop that uses them; pcg32, the project's generator elsewhere, needs 64-bit
// multiplies that AVX2 has no vector form of. Each lane has a period of 2^128 - 1 and
// passes BigCrush (the authors' tests).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "enskog/core/rng.hpp"

namespace enskog {

inline constexpr std::size_t xoshiro_lane_count = 16;

struct XoshiroLanes {
  // Word j of every lane's state, lane by lane: s[j][k] is word j of lane k.
  std::array<std::array<std::uint32_t, xoshiro_lane_count>, 4> s{};
};

// Lane k's state is four words drawn from pcg32(seed, rng_lane_stream_id(stream, k)) (a
// state of all zeros, which xoshiro cannot leave, is replaced by one).
XoshiroLanes make_xoshiro_lanes(std::uint64_t seed, RngStream stream);

// PCG stream ids of their own for the lanes' seeds, apart from those of RngStream.
inline std::uint64_t rng_lane_stream_id(RngStream stream, std::size_t lane) {
  return 256U * static_cast<std::uint64_t>(stream) + lane;
}

// One step of one lane: its next word, from its four state words (a loop over the lanes
// that calls this vectorises, eight or sixteen lanes in one register per state word).
[[gnu::always_inline]] inline std::uint32_t xoshiro_next(std::uint32_t& s0, std::uint32_t& s1, std::uint32_t& s2,
                                                         std::uint32_t& s3) {
  const auto rotl = [](std::uint32_t x, int k) { return (x << k) | (x >> (32 - k)); };
  const std::uint32_t out = rotl(s0 + s3, 7) + s0;
  const std::uint32_t t = s1 << 9;
  s2 ^= s0;
  s3 ^= s1;
  s1 ^= s2;
  s0 ^= s3;
  s2 ^= t;
  s3 = rotl(s3, 11);
  return out;
}

// Steps of xoshiro128++ move its 128-bit state by a map that is linear over GF(2) (xors,
// shifts and rotations of the state words): `steps` steps are one 128 x 128 bit matrix,
// kept by columns (column b is the image of state bit b, word b / 32's bit b % 32).
// Applied to every lane, it moves each `steps` words on without drawing them: a thread
// drawing the later rows of a pass starts where the rows before leave the lanes.
struct XoshiroJump {
  std::array<std::array<std::uint32_t, 4>, 128> column{};
};
XoshiroJump xoshiro_jump(std::uint64_t steps);  // by squaring: about 2 log2(steps) products
void jump_lanes(const XoshiroJump& jump, XoshiroLanes& lanes);

// Every lane's state as text (one lane per line, its four words in decimal), for
// checkpoints; false if text is not sixteen such lines, none all zeros.
std::string xoshiro_lanes_state(const XoshiroLanes& lanes);
bool set_xoshiro_lanes_state(XoshiroLanes& lanes, const std::string& text);

}  // namespace enskog
