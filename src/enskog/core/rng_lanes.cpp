#include "enskog/core/rng_lanes.hpp"

#include <sstream>

#include "enskog/core/error.hpp"

namespace enskog {

RngLanes make_rng_lanes(std::uint64_t seed, RngStream stream) {
  RngLanes lanes;
  for (std::size_t k = 0; k < rng_lane_count; ++k) lanes[k] = Rng(seed, rng_lane_stream_id(stream, k));
  return lanes;
}

// Not vectorised: GCC would emulate the 64-bit multiplies lane by lane in vector
// registers, slower than four scalar chains side by side (clang has no such attribute).
#if defined(__GNUC__) && !defined(__clang__)
#define ENSKOG_SCALAR_LOOPS [[gnu::optimize("no-tree-vectorize")]]
#else
#define ENSKOG_SCALAR_LOOPS
#endif
ENSKOG_SCALAR_LOOPS void fill_random_bits(RngLanes& lanes, std::uint32_t* out, std::size_t count) {
  if (count % rng_lane_count != 0) throw Error("fill_random_bits: the count must be a multiple of the lanes");
  RngLanes local = lanes;  // in registers, not written back after every draw
  for (std::size_t b = 0; b < count; b += rng_lane_count) {
    for (std::size_t k = 0; k < rng_lane_count; ++k) out[b + k] = local[k]();
  }
  lanes = local;
}

std::string rng_lanes_state(const RngLanes& lanes) {
  std::string text;
  for (const auto& lane : lanes) text += rng_state(lane) + "\n";
  return text;
}

bool set_rng_lanes_state(RngLanes& lanes, const std::string& text) {
  std::istringstream lines(text);
  RngLanes restored;
  for (auto& lane : restored) {
    std::string line;
    if (!std::getline(lines, line) || !set_rng_state(lane, line)) return false;
  }
  std::string rest;
  if (std::getline(lines, rest)) return false;
  lanes = restored;
  return true;
}

}  // namespace enskog
