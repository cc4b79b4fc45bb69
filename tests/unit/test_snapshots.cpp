// Snapshots (extended XYZ, .vtp + .pvd) read back by a small parser of this test and
// checked value by value against the run's final state (from its checkpoint), for both
// models; a resumed run writes the same snapshot files as an uninterrupted one; and
// init = "file" starts a run from the last frame of a snapshot (positions and
// velocities bit for bit), while bad init files are refused naming system.init_file.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "../test_support.hpp"
#include "enskog/app/interrupt.hpp"
#include "enskog/app/run_checkpoint.hpp"
#include "enskog/app/run_simulation.hpp"
#include "enskog/config/run_config.hpp"
#include "enskog/core/error.hpp"
#include "enskog/init/initial_state.hpp"

namespace enskog {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) { return enskog::testing::read_text(p.string()); }

fs::path test_dir(const std::string& name) { return enskog::testing::fresh_test_dir("snap_" + name); }

RunConfig config_of(const std::string& text) { return parse_run_config(toml::parse(text)); }

nlohmann::json run(const RunConfig& config, const fs::path& out, bool resume = false) {
  RunOptions options;
  options.out_dir = out;
  options.resume = resume;
  options.force = !resume;
  return run_simulation(config, options);
}

// The state the run ended with, from its final checkpoint (written from the very state
// the final snapshot is of).
System final_state(const fs::path& dir, const RunConfig& config) {
  CheckpointReader in = open_run_checkpoint(dir, config);
  return restore_system(in);
}

double number(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  EXPECT_EQ(*end, '\0') << "not a number: '" << s << "'";
  return v;
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream s(line);
  std::vector<std::string> w;
  for (std::string t; s >> t;) w.push_back(t);
  return w;
}

// --- an independent extended XYZ parser -------------------------------------------
struct Frame {
  std::string header;
  std::map<std::string, std::string> keys;  // key=value / key="value" of the header
  std::vector<std::vector<std::string>> rows;
};

std::vector<Frame> parse_xyz(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream s(text);
  for (std::string line; std::getline(s, line);) lines.push_back(line);
  std::vector<Frame> frames;
  std::size_t i = 0;
  const std::regex pair(R"re((\w+)=("([^"]*)"|(\S+)))re");
  while (i < lines.size()) {
    const auto n = static_cast<std::size_t>(std::stoul(lines[i]));
    EXPECT_LE(i + 2 + n, lines.size()) << "frame cut short";
    if (i + 2 + n > lines.size()) break;
    Frame f;
    f.header = lines[i + 1];
    for (auto it = std::sregex_iterator(f.header.begin(), f.header.end(), pair); it != std::sregex_iterator(); ++it) {
      f.keys[(*it)[1]] = (*it)[3].matched ? (*it)[3].str() : (*it)[4].str();
    }
    for (std::size_t k = 0; k < n; ++k) f.rows.push_back(words(lines[i + 2 + k]));
    frames.push_back(std::move(f));
    i += 2 + n;
  }
  return frames;
}

// Store indices of s in id order.
std::vector<std::size_t> by_id(const System& s) {
  std::vector<std::size_t> index(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) index[s.particles.id[i]] = i;
  return index;
}

// Every value of an XYZ frame against the system: exact doubles.
void expect_frame_is(const Frame& f, const System& s) {
  const double l = s.box.length();
  EXPECT_EQ(f.keys.at("Properties"), "species:S:1:pos:R:3:radius:R:1:velo:R:3:id:I:1");
  EXPECT_EQ(f.keys.at("pbc"), "T T T");
  const auto cell = words(f.keys.at("Lattice"));
  ASSERT_EQ(cell.size(), 9U);
  for (int k = 0; k < 9; ++k) EXPECT_EQ(number(cell[k]), k % 4 == 0 ? l : 0.0) << "Lattice entry " << k;
  EXPECT_EQ(number(f.keys.at("Time")), s.time);
  ASSERT_EQ(f.rows.size(), s.size());
  const auto index = by_id(s);
  const auto& p = s.particles;
  for (std::size_t k = 0; k < f.rows.size(); ++k) {
    const auto& r = f.rows[k];
    ASSERT_EQ(r.size(), 9U) << "row " << k;
    const std::size_t i = index[k];
    EXPECT_EQ(r[0], "P");
    EXPECT_EQ(number(r[1]), p.x[i]) << "x of id " << k;
    EXPECT_EQ(number(r[2]), p.y[i]) << "y of id " << k;
    EXPECT_EQ(number(r[3]), p.z[i]) << "z of id " << k;
    EXPECT_EQ(number(r[4]), 0.5 * s.diameter);
    EXPECT_EQ(number(r[5]), p.vx[i]) << "vx of id " << k;
    EXPECT_EQ(number(r[6]), p.vy[i]) << "vy of id " << k;
    EXPECT_EQ(number(r[7]), p.vz[i]) << "vz of id " << k;
    EXPECT_EQ(r[8], std::to_string(k));
  }
}

// The numbers between <DataArray ... Name="name" ...> and </DataArray>.
std::vector<double> vtp_array(const std::string& xml, const std::string& name) {
  const auto open = xml.find("Name=\"" + name + "\"");
  EXPECT_NE(open, std::string::npos) << name;
  if (open == std::string::npos) return {};
  const auto start = xml.find('>', open) + 1;
  const auto end = xml.find("</DataArray>", start);
  std::vector<double> v;
  for (const auto& w : words(xml.substr(start, end - start))) v.push_back(number(w));
  return v;
}

const char* soft_config = R"(
[system]
n_particles = 32
phi = 0.3
init = "fcc"
[contact]
restitution = 0.9
[run]
dt = 1.0e-4
equilibration_steps = 200
steps = 400
sample_every = 100
checkpoint_seconds = 0
[measure]
rdf_every = 0
snapshot_interval = 0.02
snapshot_format = "both"
)";

TEST(Snapshots, SoftRunFramesReadBackExactly) {
  const fs::path dir = test_dir("soft");
  const RunConfig config = config_of(soft_config);
  const auto summary = run(config, dir);
  const System end = final_state(dir, config);
  EXPECT_NEAR(end.time, 0.06, 1e-12);

  // Frames at the samples t = 0, 0.02, 0.04, 0.06; the final state is the last of them.
  const auto frames = parse_xyz(read(dir / "snapshots.xyz"));
  ASSERT_EQ(frames.size(), 4U);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(number(frames[k].keys.at("Time")), 0.02 * k, 1e-12);
  expect_frame_is(frames.back(), end);
  EXPECT_EQ(summary["snapshots"]["frames"], 4);

  // The first frame is the initial state: the FCC lattice and the seed's Maxwellian.
  System start = make_positions("fcc", 32, 0.3, 2.0, 1);
  assign_maxwell_velocities(start, 1.0, 1);
  expect_frame_is(frames.front(), start);

  // .pvd: every frame with its time; each .vtp holds the points in id order.
  const std::string pvd = read(dir / "snapshots.pvd");
  const std::regex dataset(R"re(<DataSet timestep="([^"]+)" group="" part="0" file="([^"]+)"/>)re");
  std::vector<std::pair<double, std::string>> listed;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), dataset); it != std::sregex_iterator(); ++it) {
    listed.emplace_back(number((*it)[1]), (*it)[2]);
  }
  ASSERT_EQ(listed.size(), 4U);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(listed[k].first, number(frames[k].keys.at("Time")));
    char name[64];
    std::snprintf(name, sizeof name, "snapshots/frame_%06zu.vtp", k);
    EXPECT_EQ(listed[k].second, name);
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  }
  EXPECT_FALSE(fs::exists(dir / "snapshots/frame_000004.vtp"));
  const std::string vtp = read(dir / listed.back().second);
  EXPECT_NE(vtp.find("<VTKFile type=\"PolyData\""), std::string::npos);
  EXPECT_NE(vtp.find("NumberOfPoints=\"32\""), std::string::npos);
  const auto points = vtp_array(vtp, "Points");
  const auto velocity = vtp_array(vtp, "velocity");
  const auto radius = vtp_array(vtp, "radius");
  const auto ids = vtp_array(vtp, "id");
  ASSERT_EQ(points.size(), 96U);
  ASSERT_EQ(velocity.size(), 96U);
  ASSERT_EQ(radius.size(), 32U);
  ASSERT_EQ(ids.size(), 32U);
  const auto index = by_id(end);
  const auto& p = end.particles;
  for (const std::size_t k : {std::size_t{0}, std::size_t{31}}) {
    const std::size_t i = index[k];
    EXPECT_EQ(points[3 * k], p.x[i]);
    EXPECT_EQ(points[3 * k + 1], p.y[i]);
    EXPECT_EQ(points[3 * k + 2], p.z[i]);
    EXPECT_EQ(velocity[3 * k + 2], p.vz[i]);
    EXPECT_EQ(ids[k], static_cast<double>(k));
  }
  for (const double r : radius) EXPECT_EQ(r, 1.0);
  EXPECT_EQ(vtp_array(vtp, "TimeValue").at(0), end.time);
  EXPECT_EQ(vtp_array(vtp, "BoxLength").at(0), end.box.length());
  fs::remove_all(dir);
}

const char* hard_config = R"(
[system]
model = "hard"
n_particles = 108
phi = 0.3
init = "fcc"
[contact]
restitution = 0.95
[drive]
interval = 0.1
[run]
equilibration_time = 1.0
time = 2.0
sample_interval = 0.1
checkpoint_seconds = 0
[measure]
rdf_every = 0
)";

TEST(Snapshots, HardRunFinalSnapshotOnlyByDefault) {
  const fs::path dir = test_dir("hard");
  const RunConfig config = config_of(hard_config);
  run(config, dir);
  const auto frames = parse_xyz(read(dir / "snapshots.xyz"));
  ASSERT_EQ(frames.size(), 1U);  // snapshot_interval = 0: the final one only
  const System end = final_state(dir, config);
  EXPECT_NEAR(end.time, 3.0, 1e-12);
  expect_frame_is(frames[0], end);
  EXPECT_FALSE(fs::exists(dir / "snapshots.pvd"));  // format "xyz"

  // snapshot_final = false and no interval: no snapshot at all.
  const fs::path none = dir / "none";
  run(parse_run_config(toml::parse(hard_config), {"measure.snapshot_final=false"}), none);
  EXPECT_FALSE(fs::exists(none / "snapshots.xyz"));
  fs::remove_all(dir);
}

// A run interrupted at its first safe point (SIGTERM before it starts, in a child
// process since the flag stays set), with debris a kill after the checkpoint would leave,
// then resumed: every snapshot file as in the uninterrupted run.
TEST(Snapshots, ResumeNeitherDuplicatesNorLosesFrames) {
  const fs::path dir = test_dir("resume");
  const RunConfig config = parse_run_config(
      toml::parse(hard_config),
      {"measure.snapshot_interval=0.25", "measure.snapshot_format=\"both\"", "measure.bond_order_interval=0.5"});
  run(config, dir / "full");
  const fs::path part = dir / "part";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    install_interrupt_handlers();
    ::raise(SIGTERM);
    try {
      run(config, part);
    } catch (const RunInterrupted&) {
      ::_exit(143);
    } catch (...) {
      ::_exit(1);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 143);
  ASSERT_FALSE(fs::exists(part / "summary.json"));
  const std::size_t frames_then = parse_xyz(read(part / "snapshots.xyz")).size();
  EXPECT_GE(frames_then, 1U);
  std::ofstream(part / "snapshots.xyz", std::ios::app) << "108\nLattice=\"1 0 0 0 1 0 0 0 1\" a frame after the chec";
  std::ofstream(part / "snapshots" / "frame_000001.vtp") << "<VTKFile a later frame";
  std::ofstream(part / "snapshots" / "frame_000020.vtp") << "<VTKFile of another run";
  run(config, part, true);

  const auto frames = parse_xyz(read(dir / "full" / "snapshots.xyz"));
  EXPECT_EQ(frames.size(), 13U);  // t = 0, 0.3, 0.5, 0.8, 1.0, ... 2.8, 3.0
  EXPECT_EQ(read(part / "snapshots.xyz"), read(dir / "full" / "snapshots.xyz"));
  EXPECT_EQ(read(part / "snapshots.pvd"), read(dir / "full" / "snapshots.pvd"));
  for (std::size_t k = 0; k < frames.size(); ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "snapshots/frame_%06zu.vtp", k);
    EXPECT_EQ(read(part / name), read(dir / "full" / name)) << name;
  }
  EXPECT_FALSE(fs::exists(part / "snapshots" / "frame_000013.vtp"));
  EXPECT_FALSE(fs::exists(part / "snapshots" / "frame_000020.vtp"));
  EXPECT_EQ(read(part / "timeseries.csv"), read(dir / "full" / "timeseries.csv"));
  // The bond order (another observer that only reads the System) resumes alike.
  const std::string bond_order = read(dir / "full" / "bond_order.csv");
  EXPECT_EQ(std::count(bond_order.begin(), bond_order.end(), '\n'), 8)  // header, t = 0, 0.5, ... 3.0
      << bond_order;
  EXPECT_EQ(read(part / "bond_order.csv"), read(dir / "full" / "bond_order.csv"));

  // Resuming the finished run writes the final snapshot again, not once more.
  run(config, part, true);
  EXPECT_EQ(read(part / "snapshots.xyz"), read(dir / "full" / "snapshots.xyz"));
  fs::remove_all(dir);
}

// Run A ends; run B starts from A's snapshots.xyz: its initial state is A's final one.
TEST(Snapshots, InitFileRoundTrip) {
  const fs::path dir = test_dir("init_file");
  const RunConfig a_config = config_of(hard_config);
  run(a_config, dir / "a");
  const System a_end = final_state(dir / "a", a_config);

  // The config file names the snapshot relative to its own directory.
  const fs::path b_toml = dir / "b.toml";
  std::string text = hard_config;
  text.replace(text.find("init = \"fcc\""), 12, "init = \"file\"\ninit_file = \"a/snapshots.xyz\"");
  std::ofstream(b_toml) << text << "snapshot_interval = 1.0\n";
  const RunConfig b_config = load_run_config(b_toml);
  EXPECT_EQ(fs::path(b_config.system.init_file), fs::absolute(dir / "a" / "snapshots.xyz").lexically_normal());
  EXPECT_EQ(b_config.system.init_velocities, "auto");

  InitOptions options;
  options.file = b_config.system.init_file;
  options.hard_spheres = true;
  const InitialState start = make_initial_state("file", 108, 0.3, 2.0, options);
  EXPECT_TRUE(start.has_velocities);
  EXPECT_EQ(start.system.box.length(), a_end.box.length());
  const auto index = by_id(a_end);
  for (std::size_t k = 0; k < 108; ++k) {
    const std::size_t i = index[k];
    EXPECT_EQ(start.system.particles.id[k], k);
    EXPECT_EQ(start.system.particles.position(k).x, a_end.particles.x[i]);
    EXPECT_EQ(start.system.particles.position(k).y, a_end.particles.y[i]);
    EXPECT_EQ(start.system.particles.position(k).z, a_end.particles.z[i]);
    EXPECT_EQ(start.system.particles.velocity(k).x, a_end.particles.vx[i]);
    EXPECT_EQ(start.system.particles.velocity(k).y, a_end.particles.vy[i]);
    EXPECT_EQ(start.system.particles.velocity(k).z, a_end.particles.vz[i]);
  }

  // Run B itself: its frame at t = 0 holds A's final particles, line for line.
  run(b_config, dir / "b");
  const auto b_frames = parse_xyz(read(dir / "b" / "snapshots.xyz"));
  const auto a_frames = parse_xyz(read(dir / "a" / "snapshots.xyz"));
  ASSERT_EQ(b_frames.size(), 4U);  // t = 0, 1, 2, 3
  EXPECT_EQ(number(b_frames[0].keys.at("Time")), 0.0);
  EXPECT_EQ(b_frames[0].rows, a_frames.back().rows);

  // "maxwell" keeps the positions and draws new velocities.
  const RunConfig b_maxwell = load_run_config(b_toml, {"system.init_velocities=\"maxwell\""});
  run(b_maxwell, dir / "b_maxwell");
  const auto m_frames = parse_xyz(read(dir / "b_maxwell" / "snapshots.xyz"));
  ASSERT_FALSE(m_frames.empty());
  EXPECT_EQ(m_frames[0].rows[5][1], a_frames.back().rows[5][1]);
  EXPECT_NE(m_frames[0].rows[5][5], a_frames.back().rows[5][5]);

  // A soft run from the same file starts from the same positions.
  const RunConfig soft = parse_run_config(
      toml::parse(std::string("[system]\nn_particles = 108\nphi = 0.3\ninit = \"file\"\ninit_file = \"") +
                  b_config.system.init_file + "\"\n[run]\nsteps = 100\nsample_every = 50\nequilibration_steps = 0\n"));
  InitOptions soft_options;
  soft_options.file = soft.system.init_file;
  const InitialState soft_start = make_initial_state("file", 108, 0.3, 2.0, soft_options);
  EXPECT_EQ(soft_start.system.particles.x, start.system.particles.x);
  EXPECT_EQ(soft_start.system.particles.vz, start.system.particles.vz);
  fs::remove_all(dir);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// A good 32-particle frame (FCC at phi = 0.3) with optional edits.
std::string fcc_frame(std::size_t n = 32, double length = -1.0) {
  System s = make_positions("fcc", 32, 0.3, 2.0, 1);
  if (length < 0) length = s.box.length();
  std::ostringstream out;
  out.precision(17);
  out << n << "\nLattice=\"" << length << " 0 0 0 " << length << " 0 0 0 " << length
      << "\" Properties=species:S:1:pos:R:3:id:I:1 Time=0\n";
  for (std::size_t i = 0; i < n; ++i) {
    out << "P " << s.particles.x[i] << " " << s.particles.y[i] << " " << s.particles.z[i] << " " << i << "\n";
  }
  return out.str();
}

TEST(Snapshots, BadInitFilesAreRefusedNamingTheKey) {
  const fs::path dir = test_dir("bad");
  const double l = box_length_for(32, 0.3, 2.0);
  const auto refuse = [&](const std::string& name, const std::string& text, const std::string& must_mention,
                          bool hard = false) {
    const fs::path file = dir / (name + ".xyz");
    std::ofstream(file) << text;
    InitOptions options;
    options.file = file;
    options.hard_spheres = hard;
    const std::string e = error_of([&] { (void)make_initial_state("file", 32, 0.3, 2.0, options); });
    EXPECT_NE(e.find("system.init_file"), std::string::npos) << name << ": " << e;
    EXPECT_NE(e.find(must_mention), std::string::npos) << name << ": " << e;
  };
  // The good file is accepted, without velocities.
  {
    std::ofstream(dir / "good.xyz") << fcc_frame();
    InitOptions options;
    options.file = dir / "good.xyz";
    options.hard_spheres = true;
    EXPECT_FALSE(make_initial_state("file", 32, 0.3, 2.0, options).has_velocities);
  }
  refuse("empty", "", "empty file");
  {
    InitOptions options;
    options.file = dir / "does_not_exist.xyz";
    const std::string e = error_of([&] { (void)make_initial_state("file", 32, 0.3, 2.0, options); });
    EXPECT_NE(e.find("system.init_file"), std::string::npos) << e;
    EXPECT_NE(e.find("not a readable file"), std::string::npos) << e;
  }
  refuse("wrong_n", fcc_frame(31), "has 31 particles, but system.n_particles = 32");
  refuse("wrong_box", fcc_frame(32, 1.01 * l), "box length");
  refuse("not_a_count", "thirty-two\n", "line 1: expected the particle count");
  const std::string whole = fcc_frame();
  refuse("cut_short", whole.substr(0, whole.rfind("\nP ", whole.size() - 2) + 1),
         "line 33: the frame of 32 particles that starts at line 1 is cut short: it has 31 of its 32");
  std::string bad_number = fcc_frame();
  bad_number.replace(bad_number.find("\nP ", bad_number.find("\nP ") + 1) + 3, 1, "x");  // line 4
  refuse("bad_number", bad_number, "line 4:");
  std::string no_lattice = fcc_frame();
  no_lattice.replace(no_lattice.find("Lattice="), 8, "Lattic=");
  refuse("no_lattice", no_lattice, "no Lattice");
  std::string columns = fcc_frame();
  columns.replace(columns.rfind(" 31\n"), 4, "\n");
  refuse("columns", columns, "line 34: expected 5 columns");
  std::string twice = fcc_frame();
  twice.replace(twice.rfind(" 31\n"), 4, " 30\n");
  refuse("duplicate_id", twice, "id 30 appears twice");
  // Two spheres 0.5 d apart: refused for hard spheres, accepted for soft ones.
  std::string overlap = fcc_frame();
  const auto second = overlap.find("\nP ", overlap.find("\nP ") + 1) + 1;
  const auto end = overlap.find('\n', second);
  System s = make_positions("fcc", 32, 0.3, 2.0, 1);
  std::ostringstream moved;
  moved.precision(17);
  moved << "P " << s.particles.x[0] + 1.0 << " " << s.particles.y[0] << " " << s.particles.z[0] << " 1";
  overlap.replace(second, end - second, moved.str());
  refuse("overlap", overlap, "particles 0 and 1 overlap by 0.5 d", true);
  {
    std::ofstream(dir / "overlap_soft.xyz") << overlap;
    InitOptions options;
    options.file = dir / "overlap_soft.xyz";
    EXPECT_NO_THROW((void)make_initial_state("file", 32, 0.3, 2.0, options));
  }
  // The config: init = "file" needs init_file, which applies only to it; velocities
  // asked from a file without them.
  EXPECT_NE(error_of([] { config_of("[system]\nn_particles = 32\ninit = \"file\"\n"); }).find("system.init_file"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              config_of("[system]\nn_particles = 32\ninit_file = \"a.xyz\"\n");
            }).find("'system.init_file' only applies to system.init = \"file\""),
            std::string::npos);
  EXPECT_NE(error_of([] {
              config_of("[system]\nn_particles = 32\ninit = \"file\"\ninit_file = \"a\"\ninit_velocities = \"x\"\n");
            }).find("system.init_velocities"),
            std::string::npos);
  const RunConfig wants_velocities = config_of("[system]\nn_particles = 32\ninit = \"file\"\ninit_file = \"" +
                                               (dir / "good.xyz").string() + "\"\ninit_velocities = \"file\"\n");
  const std::string e = error_of([&] { run(wants_velocities, dir / "out"); });
  EXPECT_NE(e.find("system.init_velocities"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(dir / "out")) << "nothing is written for a bad init file";
  fs::remove_all(dir);
}

TEST(Snapshots, ConfigKeysAreValidated) {
  const auto mention = [](const std::string& set, const std::string& key) {
    const std::string e = error_of([&] { parse_run_config(toml::parse("[system]\nn_particles = 32\n"), {set}); });
    EXPECT_NE(e.find(key), std::string::npos) << set << ": " << e;
  };
  mention("measure.snapshot_interval=-1", "measure.snapshot_interval");
  mention("measure.snapshot_interval=1e-9", "more than 1e6 snapshots");
  mention("measure.snapshot_format=\"pdb\"", "measure.snapshot_format");
  mention("measure.snapshot_final=1", "measure.snapshot_final");
  const RunConfig c = parse_run_config(toml::parse("[system]\nn_particles = 32\n"));
  EXPECT_EQ(c.measure.snapshot_interval, 0.0);
  EXPECT_EQ(c.measure.snapshot_format, "xyz");
  EXPECT_TRUE(c.measure.snapshot_final);
  const RunConfig again =
      parse_run_config(parse_run_config(toml::parse("[system]\nn_particles = 32\n"),
                                        {"measure.snapshot_format=\"vtp\"", "measure.snapshot_interval=0.5"})
                           .to_toml());
  EXPECT_EQ(again.measure.snapshot_format, "vtp");
  EXPECT_EQ(again.measure.snapshot_interval, 0.5);
}

}  // namespace
}  // namespace enskog
