// Whole-file writes that never leave a half-written file behind: write to a temporary
// file beside the target, flush to disk, rename over the target.
#pragma once

#include <filesystem>
#include <string_view>

namespace enskog {

void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace enskog
