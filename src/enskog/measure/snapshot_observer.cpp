#include "enskog/measure/snapshot_observer.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cmath>

#include "enskog/core/error.hpp"
#include "enskog/serial/atomic_file.hpp"
#include "enskog/serial/snapshot_files.hpp"

namespace enskog {

namespace {

// Appends text with one write() (repeated only if the kernel takes part of it) and an
// fsync, so that the frame is on disk before the run continues.
void append_durably(const std::filesystem::path& path, std::string_view text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0) throw Error("cannot write " + path.string());
  write_all_and_close(fd, text, path);
}

// Removes OUT/snapshots/frame_K.vtp for every K >= keep.
void remove_vtp_frames_from(const std::filesystem::path& dir, std::size_t keep) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return;
  std::vector<std::filesystem::path> stale;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= 10 || name.rfind("frame_", 0) != 0 || name.substr(name.size() - 4) != ".vtp") continue;
    const std::string digits = name.substr(6, name.size() - 10);
    if (digits.find_first_not_of("0123456789") != std::string::npos) continue;
    if (std::stoull(digits) >= keep) stale.push_back(entry.path());
  }
  for (const auto& p : stale) std::filesystem::remove(p, ec);
}

}  // namespace

std::string SnapshotObserver::vtp_name(std::size_t frame) { return fmt::format("{}/frame_{:06d}.vtp", vtp_dir, frame); }

SnapshotObserver::SnapshotObserver(const std::filesystem::path& out_dir, const SnapshotSettings& settings,
                                   const System& system, bool resuming)
    : dir_(out_dir), settings_(settings), system_(system) {
  if (resuming) return;
  std::error_code ec;
  std::filesystem::remove(dir_ / xyz_file, ec);
  std::filesystem::remove(dir_ / pvd_file, ec);
  remove_vtp_frames_from(dir_ / vtp_dir, 0);
}

void SnapshotObserver::observe(const Sample& sample) {
  const double interval = settings_.interval;
  if (interval <= 0.0) return;
  if (sample.time < (static_cast<double>(next_index_) - 1e-9) * interval) return;
  write_frame(*sample.system);
  next_index_ = static_cast<std::uint64_t>(std::floor(sample.time / interval + 1e-9)) + 1;
}

void SnapshotObserver::write_frame(const System& system) {
  const std::size_t frame = times_.size();
  if (settings_.xyz) {
    const std::string text = format_xyz_frame(system);
    append_durably(dir_ / xyz_file, text);
    xyz_bytes_ += text.size();
  }
  times_.push_back(system.time);
  if (settings_.vtp) {
    std::error_code ec;
    std::filesystem::create_directories(dir_ / vtp_dir, ec);
    if (ec) throw Error("cannot create " + (dir_ / vtp_dir).string() + ": " + ec.message());
    write_file_atomically(dir_ / vtp_name(frame), format_vtp(system));
    std::vector<PvdEntry> entries;
    entries.reserve(times_.size());
    for (std::size_t k = 0; k < times_.size(); ++k) entries.push_back({times_[k], vtp_name(k)});
    write_file_atomically(dir_ / pvd_file, format_pvd(entries));
  }
}

void SnapshotObserver::save_state(CheckpointWriter& out) {
  out.tag("snapshots");
  out.put(times_);
  out.put(xyz_bytes_);
  out.put(next_index_);
}

void SnapshotObserver::restore_state(CheckpointReader& in) {
  in.expect_tag("snapshots");
  in.get(times_);
  in.get(xyz_bytes_);
  in.get(next_index_);
  std::error_code ec;
  if (settings_.xyz) {
    const auto path = dir_ / xyz_file;
    const auto size = std::filesystem::exists(path, ec) ? std::filesystem::file_size(path, ec) : 0;
    if (ec || size < xyz_bytes_) {
      throw Error(fmt::format("cannot resume: {} has {} bytes, fewer than the {} of the checkpoint", path.string(),
                              ec ? 0 : size, xyz_bytes_));
    }
    if (size > 0 || xyz_bytes_ > 0) std::filesystem::resize_file(path, xyz_bytes_, ec);
    if (ec) throw Error("cannot truncate " + path.string() + ": " + ec.message());
  }
  if (settings_.vtp) {
    for (std::size_t k = 0; k < times_.size(); ++k) {
      if (!std::filesystem::exists(dir_ / vtp_name(k), ec)) {
        throw Error("cannot resume: " + (dir_ / vtp_name(k)).string() + " of the checkpoint is missing");
      }
    }
    remove_vtp_frames_from(dir_ / vtp_dir, times_.size());
    std::vector<PvdEntry> entries;
    for (std::size_t k = 0; k < times_.size(); ++k) entries.push_back({times_[k], vtp_name(k)});
    write_file_atomically(dir_ / pvd_file, format_pvd(entries));
  }
}

void SnapshotObserver::finish(const std::filesystem::path& /*dir*/, nlohmann::json& summary) {
  if (settings_.final && (times_.empty() || times_.back() != system_.time)) write_frame(system_);
  nlohmann::json part = {{"frames", times_.size()},
                         {"interval", settings_.interval},
                         {"final", settings_.final},
                         {"first_time", times_.empty() ? 0.0 : times_.front()},
                         {"last_time", times_.empty() ? 0.0 : times_.back()}};
  if (settings_.xyz) part["xyz"] = xyz_file;
  if (settings_.vtp) {
    part["pvd"] = pvd_file;
    part["vtp_dir"] = vtp_dir;
  }
  summary["snapshots"] = part;
}

}  // namespace enskog
