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
