// libFuzzer target: the checkpoint reader (an `enskog run --resume` up to the engine's
// state; see fuzz_entry.hpp for what the first byte selects).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "fuzz_entry.hpp"

namespace {

// The scratch directory of this process, removed at exit.
struct ScratchDir {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("enskog_fuzz_checkpoint_" + std::to_string(::getpid()));
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ScratchDir dir;
  enskog::fuzz::checkpoint_entry(std::string_view(reinterpret_cast<const char*>(data), size), dir.path);
  return 0;
}
