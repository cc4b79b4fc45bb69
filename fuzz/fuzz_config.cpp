// libFuzzer target: the config loader (parse_run_config of a TOML text).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  enskog::fuzz::config_entry(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
