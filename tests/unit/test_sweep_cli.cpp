// `enskog sweep` end to end: every point runs once into its own directory, results.csv
// has one row per point, a rerun skips finished points, and a sweep killed with SIGKILL
// part-way finishes on the rerun with the same results as an uninterrupted one (its
// unfinished points continue from their checkpoints, written every 10000 steps).
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

#include "../test_support.hpp"

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) { return enskog::testing::read_text(p.string()); }

int run(const std::string& args, std::string* output = nullptr) {
  const fs::path log = fs::temp_directory_path() / ("enskog_sweep_test_" + std::to_string(::getpid()) + ".log");
  const int status = std::system((std::string(ENSKOG_BINARY) + " " + args + " > " + log.string() + " 2>&1").c_str());
  if (output != nullptr) *output = read(log);
  return WEXITSTATUS(status);
}

// A sweep of 6 short points (about 0.1 s each; steps = 120000 makes them 0.3 s).
fs::path write_sweep(const fs::path& dir, int steps = 40000) {
  fs::create_directories(dir);
  const fs::path file = dir / "sweep.toml";
  std::ofstream(file) << R"(
[sweep]
name = "test"
parallel = 2
[base.system]
n_particles = 108
[base.run]
equilibration_steps = 2000
steps = )" << steps << R"(
sample_every = 100
checkpoint_every = 10000
[vary]
phi = [0.1, 0.2, 0.3]
e = [1.0, 0.9]
)";
  return file;
}

// results.csv without the wall_seconds column (the second to last), which differs between runs.
std::string without_timing(const std::string& csv) {
  std::stringstream in(csv);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    const auto last = line.rfind(',');
    const auto before = line.rfind(',', last - 1);
    out += line.substr(0, before) + line.substr(last) + "\n";
  }
  return out;
}

std::size_t count_lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(SweepCli, RunsEveryPointOnceAndSkipsThemOnARerun) {
  const fs::path dir = fs::temp_directory_path() / "enskog_sweep_cli";
  fs::remove_all(dir);
  const fs::path file = write_sweep(dir);
  const fs::path out = dir / "out";
  std::string text;
  ASSERT_EQ(run("sweep " + file.string() + " --out " + out.string(), &text), 0) << text;
  EXPECT_NE(text.find("6 run now, 0 finished before, 0 failed"), std::string::npos) << text;
  const std::string first = read(out / "results.csv");
  EXPECT_EQ(count_lines(first), 7U) << first;
  for (const auto& name : {"e=1.0_phi=0.1", "e=0.9_phi=0.3"}) {
    EXPECT_TRUE(fs::exists(out / "points" / name / "summary.json")) << name;
    EXPECT_NE(first.find(std::string("\n") + name + ",ok,soft,108,"), std::string::npos) << name;
  }
  ASSERT_EQ(run("sweep " + file.string() + " --out " + out.string(), &text), 0) << text;
  EXPECT_NE(text.find("0 run now, 6 finished before"), std::string::npos) << text;
  EXPECT_EQ(read(out / "results.csv"), first);

  // A point whose summary is gone is unfinished: it alone runs again, to the same result.
  fs::remove(out / "points" / "e=0.9_phi=0.2" / "summary.json");
  ASSERT_EQ(run("sweep " + file.string() + " --out " + out.string(), &text), 0) << text;
  EXPECT_NE(text.find("1 run now, 5 finished before"), std::string::npos) << text;
  EXPECT_EQ(without_timing(read(out / "results.csv")), without_timing(first));
}

TEST(SweepCli, KilledPartWayTheRerunFinishesWithTheSameResults) {
  const fs::path dir = fs::temp_directory_path() / "enskog_sweep_kill";
  fs::remove_all(dir);
  const fs::path file = write_sweep(dir, 120000);
  ASSERT_EQ(run("sweep " + file.string() + " --quiet --out " + (dir / "whole").string()), 0);

  const fs::path out = dir / "killed";
  const std::string out_arg = out.string();
  const std::string file_arg = file.string();
  std::vector<std::string> args = {ENSKOG_BINARY, "sweep", file_arg, "--quiet", "--out", out_arg};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(::posix_spawn(&pid, ENSKOG_BINARY, nullptr, nullptr, argv.data(), environ), 0);
  // Kill it as soon as the first point has finished (others are mid-run then).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (count_lines(read(out / "results.csv")) < 2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before it could be killed";
  const std::string partial = read(out / "results.csv");
  EXPECT_GE(count_lines(partial), 2U);
  EXPECT_LT(count_lines(partial), 7U);

  std::string text;
  ASSERT_EQ(run("sweep " + file.string() + " --out " + out.string(), &text), 0) << text;
  EXPECT_EQ(without_timing(read(out / "results.csv")), without_timing(read(dir / "whole" / "results.csv")));
  // Point by point, the time series are the uninterrupted ones, byte for byte.
  std::size_t compared = 0;
  for (const auto& entry : fs::directory_iterator(dir / "whole" / "points")) {
    const auto name = entry.path().filename();
    EXPECT_EQ(read(out / "points" / name / "timeseries.csv"), read(entry.path() / "timeseries.csv")) << name;
    ++compared;
  }
  EXPECT_EQ(compared, 6U);
}

TEST(SweepCli, RefusesAForeignDirectoryAndAChangedConfig) {
  const fs::path dir = fs::temp_directory_path() / "enskog_sweep_refuse";
  fs::remove_all(dir);
  const fs::path file = write_sweep(dir);
  fs::create_directories(dir / "foreign");
  std::ofstream(dir / "foreign" / "notes.txt") << "mine\n";
  std::string text;
  EXPECT_EQ(run("sweep " + file.string() + " --out " + (dir / "foreign").string(), &text), 2);
  EXPECT_NE(text.find("holds no sweep"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(dir / "foreign" / "results.csv"));

  const fs::path out = dir / "out";
  ASSERT_EQ(run("sweep " + file.string() + " --quiet --out " + out.string()), 0);
  std::string changed = read(file);
  changed.replace(changed.find("steps = 40000"), 13, "steps = 30000");
  std::ofstream(file) << changed;
  EXPECT_EQ(run("sweep " + file.string() + " --out " + out.string(), &text), 2);
  EXPECT_NE(text.find("was run with another config"), std::string::npos) << text;
}

}  // namespace
