// Whole-file writes that never leave a half-written file behind: write to a temporary
// file beside the target, flush to disk, rename over the target.
#pragma once

#include <filesystem>
#include <string_view>

namespace enskog {

void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

// Writes all of contents to the open descriptor fd (repeating partial writes), then
// fsyncs and closes it; throws enskog::Error naming path on any failure.
void write_all_and_close(int fd, std::string_view contents, const std::filesystem::path& path);

}  // namespace enskog
