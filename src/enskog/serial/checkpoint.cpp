#include "enskog/serial/checkpoint.hpp"

#include <fmt/format.h>

#include <fstream>

#include "enskog/serial/atomic_file.hpp"

namespace enskog {

namespace {

constexpr char magic[8] = {'E', 'N', 'S', 'K', 'O', 'G', 'C', 'K'};
constexpr std::size_t header_size = checkpoint_header_size;
static_assert(header_size == sizeof(magic) + 4 + 4 + 8 + 8);

}  // namespace

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

const char* CheckpointReader::take(std::size_t bytes) {
  if (bytes > payload_.size() - offset_) fail("it ends early");
  const char* p = payload_.data() + offset_;
  offset_ += bytes;
  return p;
}

std::size_t CheckpointReader::count(std::size_t element_size) {
  const auto n = get<std::uint64_t>();
  if (element_size > 0 && n > (payload_.size() - offset_) / element_size) fail("a length exceeds the file");
  return static_cast<std::size_t>(n);
}

void CheckpointReader::expect_tag(const char* name) {
  const std::size_t at = offset_;
  std::string found;
  get(found);
  if (found != name) fail(fmt::format("expected part '{}' at byte {}, found '{}'", name, at, found.substr(0, 40)));
}

void CheckpointReader::fail(const std::string& what) const {
  throw Error("checkpoint '" + where_ + "' is corrupted or incompatible: " + what);
}

void write_checkpoint(const std::filesystem::path& path, CheckpointWriter& writer) {
  const std::string_view payload = writer.payload();
  const std::uint32_t format = checkpoint_format_version;
  const std::uint32_t reserved = 0;
  const std::uint64_t size = payload.size();
  const std::uint64_t checksum = fnv1a64(payload);
  char* header = writer.buffer_.data();
  std::memcpy(header, magic, sizeof(magic));
  std::memcpy(header + 8, &format, 4);
  std::memcpy(header + 12, &reserved, 4);
  std::memcpy(header + 16, &size, 8);
  std::memcpy(header + 24, &checksum, 8);
  write_file_atomically(path, writer.buffer_);
}

CheckpointReader read_checkpoint(const std::filesystem::path& path) {
  const std::string where = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error("no checkpoint '" + where + "' (not a file)");
  const auto bytes = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (ec || !in) throw Error("cannot read checkpoint '" + where + "'");
  std::string file(static_cast<std::size_t>(bytes), '\0');
  if (!in.read(file.data(), static_cast<std::streamsize>(file.size()))) {
    throw Error("cannot read checkpoint '" + where + "'");
  }
  if (file.size() < header_size || std::memcmp(file.data(), magic, sizeof(magic)) != 0) {
    throw Error("'" + where + "' is not an enskog checkpoint (bad magic or too short)");
  }
  std::uint32_t format = 0;
  std::uint64_t size = 0;
  std::uint64_t checksum = 0;
  std::memcpy(&format, file.data() + 8, 4);
  std::memcpy(&size, file.data() + 16, 8);
  std::memcpy(&checksum, file.data() + 24, 8);
  if (format != checkpoint_format_version) {
    throw Error(fmt::format("checkpoint '{}' has format version {}; this enskog reads version {}", where, format,
                            checkpoint_format_version));
  }
  if (size != file.size() - header_size) {
    throw Error(fmt::format("checkpoint '{}' is corrupted: payload of {} bytes announced, {} present", where, size,
                            file.size() - header_size));
  }
  if (fnv1a64(std::string_view(file).substr(header_size)) != checksum) {
    throw Error("checkpoint '" + where + "' is corrupted: checksum mismatch");
  }
  return CheckpointReader(std::move(file), where, header_size);
}

}  // namespace enskog
