// libFuzzer target: the sweep file parser (parse_sweep of a TOML text; base files are
// looked up in examples/).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  enskog::fuzz::sweep_entry(std::string_view(reinterpret_cast<const char*>(data), size), ENSKOG_SOURCE_DIR "/examples");
  return 0;
}
