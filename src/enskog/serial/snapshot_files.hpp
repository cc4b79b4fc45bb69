// Particle snapshots on disk: extended XYZ (OVITO, ASE), VTK PolyData .vtp with a .pvd
// collection (ParaView), and a reader of the last frame of an extended XYZ file (the
// initial state `system.init = "file"`).
//
// Both writers list the particles in id order (the store is reordered for locality),
// positions as the System holds them (not folded into the box: between list builds a
// particle may be up to a list build's move outside [0, L)), every double with %.17g so
// that it reads back to the same bits. One extended XYZ frame:
//
//   N
//   Lattice="L 0 0 0 L 0 0 0 L" Properties=species:S:1:pos:R:3:radius:R:1:velo:R:3:id:I:1 Time=t pbc="T T T"
//   P x y z radius vx vy vz id        (N lines)
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "enskog/core/system.hpp"

namespace enskog {

// One extended XYZ frame of the system at its time (see above), ending in a newline.
std::string format_xyz_frame(const System& system);

// One VTK XML PolyData file (ASCII): the particles as Points with one vertex cell each,
// PointData radius, velocity and id, FieldData TimeValue and BoxLength.
std::string format_vtp(const System& system);

// A ParaView collection: one DataSet per (time, file), files relative to the .pvd.
struct PvdEntry {
  double time;
  std::string file;
};
std::string format_pvd(const std::vector<PvdEntry>& entries);

// The last frame of an extended XYZ file. Particles in id order (by the id column if
// there is one, else in the order of the lines; the ids must then be 0 .. N-1).
struct XyzFrame {
  std::size_t line = 0;     // line number (1-based) of the frame's count line
  double box_length = 0.0;  // from Lattice, which must be a cube
  std::optional<double> time;
  std::vector<Vec3> positions;
  std::optional<std::vector<Vec3>> velocities;  // from a velo:R:3 column
  std::optional<std::vector<double>> radii;     // from a radius:R:1 column
};
// Throws Error "PATH line K: what is wrong" for a file that is not extended XYZ, a frame
// cut short, a non-cubic or missing Lattice, a missing pos column, bad or duplicate ids.
XyzFrame read_last_xyz_frame(const std::filesystem::path& path);

}  // namespace enskog
