// Particle snapshots for OVITO and ParaView (formats in serial/snapshot_files.hpp): at the
// first sample at or after each multiple of `interval` of simulated time (t = 0
// included; 0: none during the run), and of the final state in finish() unless the last
// frame already is of that time.
//
//   xyz: every frame appended to OUT/snapshots.xyz: the frame is formatted into a
//        buffer and appended with one write() and an fsync, so a frame is on disk whole
//        before the run goes on; only a kill during that one write can leave a partial
//        last frame, which --resume cuts away.
//   vtp: one file per frame, OUT/snapshots/frame_NNNNNN.vtp (N from 0), each written
//        atomically, and OUT/snapshots.pvd listing them with their times, rewritten
//        atomically after every frame.
//
// The observer only reads the System, so snapshots never change a trajectory. A
// checkpoint holds the frames written so far (their times) and the byte length of
// snapshots.xyz; restore_state cuts snapshots.xyz back to it, removes later .vtp files
// and rewrites the .pvd, so a resumed run's snapshots are those of an uninterrupted one.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "enskog/measure/observer.hpp"

namespace enskog {

struct SnapshotSettings {
  double interval = 0.0;  // simulated time between snapshots; 0: only the final one
  bool xyz = true;
  bool vtp = false;
  bool final = true;
};

class SnapshotObserver final : public Observer {
 public:
  // system: the run's System, read for the final snapshot in finish(). A new run
  // (not resuming) removes the snapshot files an earlier run left in out_dir (--force).
  SnapshotObserver(const std::filesystem::path& out_dir, const SnapshotSettings& settings, const System& system,
                   bool resuming = false);
  void observe(const Sample& sample) override;
  void finish(const std::filesystem::path& dir, nlohmann::json& summary) override;
  void save_state(CheckpointWriter& out) override;
  void restore_state(CheckpointReader& in) override;

  [[nodiscard]] std::size_t frames() const { return times_.size(); }

  static constexpr const char* xyz_file = "snapshots.xyz";
  static constexpr const char* pvd_file = "snapshots.pvd";
  static constexpr const char* vtp_dir = "snapshots";
  // "snapshots/frame_000012.vtp" for frame 12.
  static std::string vtp_name(std::size_t frame);

 private:
  void write_frame(const System& system);

  std::filesystem::path dir_;
  SnapshotSettings settings_;
  const System& system_;
  std::vector<double> times_;     // of the frames written
  std::uint64_t xyz_bytes_ = 0;   // length of snapshots.xyz after the last frame
  std::uint64_t next_index_ = 0;  // the next snapshot is due at next_index_ * interval
};

}  // namespace enskog
