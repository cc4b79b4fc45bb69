// `enskog sweep` end to end: every point runs once into its own directory, results.csv
// has one row per point, a rerun skips finished points, and a sweep killed with SIGKILL
// part-way finishes on the rerun with the same results as an uninterrupted one (its
// unfinished points continue from their checkpoints, written every 10000 steps). Shards
// (--shard i/n, one after the other or at once) and MPI ranks (mpirun -np 2) give the
// serial sweep's results.csv.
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
#include <vector>

extern char** environ;

#include "../test_support.hpp"

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) { return enskog::testing::read_text(p.string()); }

int run(const std::string& args, std::string* output = nullptr) { return enskog::testing::run_enskog(args, output); }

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
  const fs::path dir = enskog::testing::scratch_root() / "enskog_sweep_cli";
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
  const fs::path dir = enskog::testing::scratch_root() / "enskog_sweep_kill";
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
  const fs::path dir = enskog::testing::scratch_root() / "enskog_sweep_refuse";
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

// The data rows of a results.csv, in order.
std::vector<std::string> rows(const std::string& csv) {
  std::stringstream in(csv);
  std::vector<std::string> out;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

pid_t spawn(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (::posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(SweepShards, EachShardRunsItsPointsAndTogetherTheyGiveTheSerialTable) {
  const fs::path dir = enskog::testing::scratch_root() / "enskog_sweep_shards";
  fs::remove_all(dir);
  const fs::path file = write_sweep(dir);
  ASSERT_EQ(run("sweep " + file.string() + " --quiet --out " + (dir / "serial").string()), 0);
  const std::string serial = without_timing(read(dir / "serial" / "results.csv"));
  const std::vector<std::string> serial_rows = rows(serial);
  ASSERT_EQ(serial_rows.size(), 6U);

  // One after the other: shard 1 of 2 alone holds the odd points, then both all of them.
  const fs::path out = dir / "sequential";
  std::string text;
  ASSERT_EQ(run("sweep " + file.string() + " --shard 1/2 --out " + out.string(), &text), 0) << text;
  EXPECT_NE(text.find("shard 1/2 (3 of 6 points): 3 points: 3 run now"), std::string::npos) << text;
  EXPECT_EQ(rows(without_timing(read(out / "results.csv"))),
            (std::vector<std::string>{serial_rows[1], serial_rows[3], serial_rows[5]}));
  ASSERT_EQ(run("sweep " + file.string() + " --shard 0/2 --quiet --out " + out.string()), 0);
  EXPECT_EQ(without_timing(read(out / "results.csv")), serial);
  // A whole rerun finds everything done.
  ASSERT_EQ(run("sweep " + file.string() + " --out " + out.string(), &text), 0) << text;
  EXPECT_NE(text.find("0 run now, 6 finished before"), std::string::npos) << text;

  // At once, in one directory, with shard counts that overlap (0/2 and 0/3 share point 0):
  // every point runs once, under its lock, and the table is the serial one.
  const fs::path together = dir / "together";
  std::vector<pid_t> pids;
  for (const char* shard : {"0/2", "1/2", "0/3"}) {
    pids.push_back(
        spawn({ENSKOG_BINARY, "sweep", file.string(), "--quiet", "--shard", shard, "--out", together.string()}));
  }
  for (const pid_t pid : pids) EXPECT_EQ(wait_for(pid), 0);
  EXPECT_EQ(without_timing(read(together / "results.csv")), serial);
  for (const auto& entry : fs::directory_iterator(dir / "serial" / "points")) {
    const auto name = entry.path().filename();
    EXPECT_EQ(read(together / "points" / name / "timeseries.csv"), read(entry.path() / "timeseries.csv")) << name;
  }
}

TEST(SweepShards, ABadShardIsRefusedNamingTheOption) {
  const fs::path dir = enskog::testing::scratch_root() / "enskog_sweep_bad_shard";
  fs::remove_all(dir);
  const fs::path file = write_sweep(dir);
  for (const char* shard : {"2/2", "-1/2", "1/0", "a/2", "1", "1/2x"}) {
    std::string text;
    EXPECT_EQ(run("sweep " + file.string() + " --shard " + shard + " --out " + (dir / "out").string(), &text), 2)
        << shard;
    EXPECT_NE(text.find("--shard = '" + std::string(shard) + "'"), std::string::npos) << text;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

#ifdef ENSKOG_MPIEXEC
TEST(SweepMpi, TwoRanksGiveTheSerialTable) {
  const fs::path dir = enskog::testing::scratch_root() / "enskog_sweep_mpi";
  fs::remove_all(dir);
  const fs::path file = write_sweep(dir);
  ASSERT_EQ(run("sweep " + file.string() + " --quiet --out " + (dir / "serial").string()), 0);
  // OpenMPI refuses to start as root unless told; this runs in CI containers as root.
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  const fs::path log = dir / "mpi.log";
  const std::string command = std::string(ENSKOG_MPIEXEC) + " -np 2 --oversubscribe " + ENSKOG_BINARY + " sweep " +
                              file.string() + " --quiet --out " + (dir / "mpi").string() + " > " + log.string() +
                              " 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_EQ(WEXITSTATUS(status), 0) << read(log);
  EXPECT_NE(read(log).find("6 points over 2 MPI ranks: 6 run now, 0 finished before, 0 failed"), std::string::npos)
      << read(log);
  EXPECT_EQ(without_timing(read(dir / "mpi" / "results.csv")), without_timing(read(dir / "serial" / "results.csv")));
  // Each rank ran three of the points: rank 1 the odd ones.
  std::size_t finished = 0;
  for (const auto& entry : fs::directory_iterator(dir / "mpi" / "points")) {
    finished += fs::exists(entry.path() / "summary.json") ? 1U : 0U;
  }
  EXPECT_EQ(finished, 6U);
  // --shard and MPI ranks exclude each other.
  const std::string both = std::string(ENSKOG_MPIEXEC) + " -np 1 " + ENSKOG_BINARY + " sweep " + file.string() +
                           " --shard 0/2 --out " + (dir / "both").string() + " > " + log.string() + " 2>&1";
  EXPECT_NE(WEXITSTATUS(std::system(both.c_str())), 0);
  EXPECT_NE(read(log).find("not with MPI"), std::string::npos) << read(log);
}
#endif

}  // namespace
