// Random bits in bulk from four independent PCG32 streams (pcg-cpp), drawn in turn: one
// stream's draws wait on its own state (a 64-bit multiply and add each), so interleaving
// four lets the CPU overlap them, about twice the draws per second of one stream. Each
// lane is exactly pcg32(seed, stream id), and out[4 b + k] is the b-th draw of lane k.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "enskog/core/rng.hpp"

namespace enskog {

inline constexpr std::size_t rng_lane_count = 4;
using RngLanes = std::array<Rng, rng_lane_count>;

// Lane k draws pcg32(seed, 256 stream + k): a stream id of its own, apart from those of
// RngStream (PCG's streams are distinct sequences).
inline std::uint64_t rng_lane_stream_id(RngStream stream, std::size_t lane) {
  return 256U * static_cast<std::uint64_t>(stream) + lane;
}

RngLanes make_rng_lanes(std::uint64_t seed, RngStream stream);

// Fills out[0, count) with random 32-bit words; count must be a multiple of rng_lane_count.
void fill_random_bits(RngLanes& lanes, std::uint32_t* out, std::size_t count);

// Every lane's state as text (pcg's own format, one lane per line), for checkpoints; false
// if text is not what rng_lanes_state wrote.
std::string rng_lanes_state(const RngLanes& lanes);
bool set_rng_lanes_state(RngLanes& lanes, const std::string& text);

}  // namespace enskog
