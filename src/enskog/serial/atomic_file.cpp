#include "enskog/serial/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "enskog/core/error.hpp"

namespace enskog {

void write_all_and_close(int fd, std::string_view contents, const std::filesystem::path& path) {
  std::size_t done = 0;
  while (done < contents.size()) {
    const ssize_t w = ::write(fd, contents.data() + done, contents.size() - done);
    if (w <= 0) {
      ::close(fd);
      throw Error("write failed: " + path.string());
    }
    done += static_cast<std::size_t>(w);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) throw Error("cannot flush " + path.string());
}

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  // The process id keeps writers in different processes (sweep shards, MPI ranks) off
  // each other's temporary file; the rename is atomic either way.
  const std::filesystem::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw Error("cannot write " + tmp.string());
  write_all_and_close(fd, contents, tmp);
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw Error("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
}

}  // namespace enskog
