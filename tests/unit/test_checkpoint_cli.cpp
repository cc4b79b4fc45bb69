// `enskog run` checkpoints end to end: a run killed with SIGKILL after a checkpoint and
// continued with --resume writes the same timeseries.csv byte for byte, and the same
// summary.json apart from its performance block, as an uninterrupted run (soft spheres
// with rescaling, with tuned random acceleration, with cohesion; hard spheres); SIGTERM
// writes a checkpoint and exits 143; a damaged checkpoint or one of another config is
// refused with exit 2 and a message that says which; a run killed before its first
// checkpoint starts again from its config.toml.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "../test_support.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) { return enskog::testing::read_text(p.string()); }

fs::path test_dir(const std::string& name) { return enskog::testing::fresh_test_dir("ckpt_" + name); }

// Runs enskog with args (no shell), output to dir/log; returns the exit status.
int run(const std::vector<std::string>& args, const fs::path& log, std::string* output = nullptr) {
  std::string command = std::string(ENSKOG_BINARY);
  for (const auto& a : args) command += " '" + a + "'";
  const int status = std::system((command + " > '" + log.string() + "' 2>&1").c_str());
  if (output != nullptr) *output = read(log);
  return WEXITSTATUS(status);
}

pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> all{ENSKOG_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, ENSKOG_BINARY, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

bool wait_for(const fs::path& file, pid_t pid) {
  for (int i = 0; i < 20000; ++i) {
    if (fs::exists(file)) return true;
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return false;  // ended first
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  return false;
}

std::string summary_without_performance(const fs::path& dir) {
  auto summary = nlohmann::json::parse(read(dir / "summary.json"));
  summary.erase("performance");
  return summary.dump(1);
}

void expect_same_output(const fs::path& a, const fs::path& b) {
  ASSERT_TRUE(fs::exists(b / "summary.json"));
  EXPECT_EQ(read(a / "timeseries.csv"), read(b / "timeseries.csv"));
  EXPECT_EQ(summary_without_performance(a), summary_without_performance(b));
  for (const char* f :
       {"rdf.csv", "velocity_histograms.csv", "pressure_tensor.csv", "shear_profile.csv", "green_kubo.csv"}) {
    EXPECT_EQ(fs::exists(a / f), fs::exists(b / f)) << f;
    if (fs::exists(a / f)) EXPECT_EQ(read(a / f), read(b / f)) << f;
  }
}

// Starts `enskog run config --out part`, waits until it has written part/file, lets it
// run on for `after`, and kills it with SIGKILL; fails if it ended before.
void kill_run_once_written(const fs::path& config, const fs::path& part, const std::string& file,
                           std::chrono::milliseconds after) {
  const pid_t pid = spawn({"run", config.string(), "--out", part.string(), "--quiet"}, part.parent_path() / "part.log");
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for(part / file, pid)) << "the run ended before it wrote " << file;
  std::this_thread::sleep_for(after);
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
}

// Runs config once through and once killed (SIGKILL) a little after its first
// checkpoint and resumed, and compares.
void expect_exact_resume(const std::string& name, const std::string& config_text) {
  const fs::path dir = test_dir(name);
  const fs::path config = dir / "run.toml";
  std::ofstream(config) << config_text;
  std::string text;
  ASSERT_EQ(run({"run", config.string(), "--out", (dir / "full").string(), "--quiet"}, dir / "full.log", &text), 0)
      << text;
  const fs::path part = dir / "part";
  kill_run_once_written(config, part, "checkpoint.bin", std::chrono::milliseconds(15));
  if (::testing::Test::HasFatalFailure()) return;
  ASSERT_FALSE(fs::exists(part / "summary.json"));
  ASSERT_EQ(run({"run", "--resume", part.string(), "--quiet"}, dir / "resume.log", &text), 0) << text;
  expect_same_output(dir / "full", part);
  fs::remove_all(dir);
}

TEST(CheckpointCli, SoftRescaleKilledAndResumedIsIdentical) {
  expect_exact_resume("soft_rescale", R"(
[system]
n_particles = 256
phi = 0.3
init = "fcc"
[contact]
stiffness = 7.0e4
restitution = 0.9
[drive]
kind = "rescale"
temperature = 1.0
[run]
dt = 1.0e-4
equilibration_steps = 4000
steps = 60000
sample_every = 50
checkpoint_every = 5000
[measure]
histogram_times = [0.2, 3.0, 6.0]
rdf_every = 5
)");
}

// config with each line `from` replaced by `to` (every `from` must be there).
std::string edited(std::string config, std::initializer_list<std::pair<std::string, std::string>> changes) {
  for (const auto& [from, to] : changes) {
    const std::size_t at = config.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) config.replace(at, from.size(), to);
  }
  return config;
}

const std::string soft_random_acceleration_config = R"(
[system]
n_particles = 108
phi = 0.4
init = "random"
[contact]
stiffness = 7.0e4
restitution = 0.9
[drive]
kind = "random_acceleration"
temperature = 1.0
tune_window = 300
[run]
dt = 1.0e-4
equilibration_steps = 12000
steps = 24000
sample_every = 50
seed = 2
checkpoint_every = 5000
)";

TEST(CheckpointCli, SoftTunedRandomAccelerationKilledAndResumedIsIdentical) {
  expect_exact_resume("soft_random_acceleration", soft_random_acceleration_config);
}

// On two threads with two groups of 2048 particles, each thread draws its part of the
// kicks (from the lanes jumped to its first row): the resumed run draws the same.
TEST(CheckpointCli, SoftRandomAccelerationInPartsOnTwoThreadsKilledAndResumedIsIdentical) {
  expect_exact_resume(
      "soft_random_acceleration_parts",
      edited(soft_random_acceleration_config, {{"n_particles = 108", "n_particles = 4000"},
                                               {"init = \"random\"", "init = \"fcc\""},
                                               {"equilibration_steps = 12000", "equilibration_steps = 6000"},
                                               {"steps = 24000", "steps = 30000"},
                                               {"seed = 2", "seed = 3"},
                                               {"checkpoint_every", "threads = 2\ncheckpoint_every"}}));
}

TEST(CheckpointCli, SoftCohesiveKilledAndResumedIsIdentical) {
  expect_exact_resume("soft_cohesive", R"(
[system]
n_particles = 256
phi = 0.3
init = "random"
[contact]
stiffness = 7.0e4
restitution = 1.0
hamaker = 3.0e-10
z0 = 8.0e-6
cohesion_range = 0.2
[drive]
kind = "rescale"
temperature = 1.0
[run]
dt = 1.0e-4
equilibration_steps = 2000
steps = 40000
sample_every = 50
seed = 3
checkpoint_every = 5000
)");
}

// Lees-Edwards: the shear offset, the list's offset at its build, the peculiar driving
// and the shear observer all come back.
const std::string soft_sheared_config = R"(
[system]
n_particles = 256
phi = 0.3
init = "fcc"
[contact]
restitution = 0.9
[shear]
rate = 0.05
[drive]
kind = "random_acceleration"
temperature = 1.0
[run]
dt = 1.0e-4
equilibration_steps = 4000
steps = 60000
sample_every = 50
checkpoint_every = 5000
)";

TEST(CheckpointCli, SoftShearedKilledAndResumedIsIdentical) {
  expect_exact_resume("soft_sheared", soft_sheared_config);
}

// The offset is folded into [-L/2, L/2) only at list builds. The checkpoint here comes
// 10 steps after the offset passed L/2 (at 1 / (2 G dt) = 100 000 steps, whatever L),
// before the next build (checkpoints fall on samples, every 10 steps): the resumed run
// must keep the unfolded offset too. Without that it failed: it rebuilt the list at once.
TEST(CheckpointCli, SoftShearedResumedJustPastHalfABoxOfOffsetIsIdentical) {
  expect_exact_resume("soft_sheared_half_box",
                      edited(soft_sheared_config, {{"steps = 60000", "steps = 140000"},
                                                   {"sample_every = 50", "sample_every = 10"},
                                                   {"checkpoint_every = 5000", "checkpoint_every = 100010"}}));
}

// The event-driven engine in a sheared box: the offset's reference, the next shear
// rebuild and the peculiar energy's running sums come back with the engine.
const std::string hard_sheared_config = R"(
[system]
model = "hard"
n_particles = 256
phi = 0.3
init = "fcc"
[contact]
restitution = 0.9
[shear]
rate = 0.05
[drive]
kind = "random_acceleration"
temperature = 1.0
interval = 0.2
[run]
equilibration_time = 10.0
time = 300.0
sample_interval = 0.5
checkpoint_interval = 20.0
)";

TEST(CheckpointCli, HardShearedKilledAndResumedIsIdentical) {
  expect_exact_resume("hard_sheared", hard_sheared_config);
}

// As the soft case above: the offset passes L/2 at t = 1 / (2 G) = 10 (and every 20 after),
// and the checkpoints (every 10.5, on samples) come just past it at t = 10.5 and 31.5.
TEST(CheckpointCli, HardShearedResumedJustPastHalfABoxOfOffsetIsIdentical) {
  expect_exact_resume("hard_sheared_half_box",
                      edited(hard_sheared_config, {{"equilibration_time = 10.0", "equilibration_time = 5.0"},
                                                   {"checkpoint_interval = 20.0", "checkpoint_interval = 10.5"}}));
}

const char* hard_config = R"(
[system]
model = "hard"
n_particles = 256
phi = 0.3
init = "fcc"
[contact]
restitution = 0.9
[drive]
kind = "rescale"
temperature = 1.0
interval = 0.1
[run]
equilibration_time = 10.0
time = 300.0
sample_interval = 0.5
checkpoint_interval = 20.0
[measure]
histogram_times = [5.0, 100.0]
)";

TEST(CheckpointCli, HardRescaleKilledAndResumedIsIdentical) { expect_exact_resume("hard_rescale", hard_config); }

// A run killed before its first checkpoint (none by steps here, and the wall-clock one
// comes after a minute) is started again by --resume from its directory's config.toml,
// which says so, and ends as the uninterrupted run does.
TEST(CheckpointCli, KilledBeforeItsFirstCheckpointStartsAgainOnResume) {
  const fs::path dir = test_dir("before_first");
  const fs::path config = dir / "run.toml";
  std::ofstream(config) << R"(
[system]
n_particles = 256
phi = 0.3
init = "fcc"
[contact]
restitution = 0.9
[run]
equilibration_steps = 2000
steps = 200000
sample_every = 50
)";
  std::string text;
  ASSERT_EQ(run({"run", config.string(), "--out", (dir / "full").string(), "--quiet"}, dir / "full.log", &text), 0)
      << text;
  const fs::path part = dir / "part";
  kill_run_once_written(config, part, "config.toml", std::chrono::milliseconds(0));
  if (::testing::Test::HasFatalFailure()) return;
  ASSERT_FALSE(fs::exists(part / "checkpoint.bin"));
  ASSERT_EQ(run({"run", "--resume", part.string(), "--quiet"}, dir / "resume.log", &text), 0) << text;
  EXPECT_NE(text.find("starting it again from"), std::string::npos) << text;
  expect_same_output(dir / "full", part);
  // Without config.toml there is nothing to start from: refused, naming what is missing.
  const fs::path empty = dir / "empty";
  fs::create_directories(empty);
  EXPECT_EQ(run({"run", "--resume", empty.string()}, dir / "log", &text), 2);
  EXPECT_NE(text.find("no checkpoint"), std::string::npos) << text;
  fs::remove_all(dir);
}

// A short complete run, for the refusals.
fs::path finished_run(const fs::path& dir, const std::string& name, const std::string& phi) {
  const fs::path config = dir / (name + ".toml");
  std::ofstream(config) << "[system]\nn_particles = 108\nphi = " << phi
                        << "\n[run]\nequilibration_steps = 0\nsteps = 2000\nsample_every = 100\n";
  const fs::path out = dir / name;
  EXPECT_EQ(run({"run", config.string(), "--out", out.string(), "--quiet"}, dir / (name + ".log")), 0);
  return out;
}

TEST(CheckpointCli, RefusesADamagedCheckpoint) {
  const fs::path dir = test_dir("damaged");
  const fs::path out = finished_run(dir, "a", "0.3");
  const fs::path file = out / "checkpoint.bin";
  std::string bytes = read(file);
  ASSERT_GT(bytes.size(), 1000U);
  bytes[bytes.size() / 2] ^= 0x01;
  std::ofstream(file, std::ios::binary) << bytes;
  std::string text;
  EXPECT_EQ(run({"run", "--resume", out.string()}, dir / "log", &text), 2);
  EXPECT_NE(text.find("corrupted: checksum mismatch"), std::string::npos) << text;
  std::ofstream(file, std::ios::binary) << bytes.substr(0, 100);
  EXPECT_EQ(run({"run", "--resume", out.string()}, dir / "log", &text), 2);
  EXPECT_NE(text.find("corrupted"), std::string::npos) << text;
  fs::remove(file);
  EXPECT_EQ(run({"run", "--resume", out.string()}, dir / "log", &text), 2);
  EXPECT_NE(text.find("no checkpoint"), std::string::npos) << text;
  fs::remove_all(dir);
}

TEST(CheckpointCli, RefusesACheckpointOfAnotherConfig) {
  const fs::path dir = test_dir("other_config");
  const fs::path a = finished_run(dir, "a", "0.3");
  const fs::path b = finished_run(dir, "b", "0.2");
  std::string text;
  // Another config file given for the directory.
  EXPECT_EQ(run({"run", (dir / "b.toml").string(), "--resume", a.string()}, dir / "log", &text), 2);
  EXPECT_NE(text.find("another config"), std::string::npos) << text;
  EXPECT_NE(text.find("system.phi"), std::string::npos) << text;
  // Another run's checkpoint copied into the directory.
  fs::copy_file(a / "checkpoint.bin", b / "checkpoint.bin", fs::copy_options::overwrite_existing);
  EXPECT_EQ(run({"run", "--resume", b.string()}, dir / "log", &text), 2);
  EXPECT_NE(text.find("another config"), std::string::npos) << text;
  // The same config with other checkpoint settings is accepted.
  EXPECT_EQ(run({"run", (dir / "a.toml").string(), "--set", "run.checkpoint_seconds=5", "--resume", a.string()},
                dir / "log", &text),
            0)
      << text;
  fs::remove_all(dir);
}

TEST(CheckpointCli, SigtermWritesACheckpointAndTheResumeCompletesIdentically) {
  const fs::path dir = test_dir("sigterm");
  const fs::path config = dir / "run.toml";
  std::ofstream(config) << hard_config;
  std::string text;
  ASSERT_EQ(run({"run", config.string(), "--out", (dir / "full").string(), "--quiet"}, dir / "full.log", &text), 0)
      << text;
  const fs::path part = dir / "part";
  const pid_t pid =
      spawn({"run", config.string(), "--set", "run.checkpoint_interval=0", "--out", part.string(), "--quiet"},
            dir / "part.log");
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for(part / "timeseries.csv", pid));
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "the run did not exit by itself";
  EXPECT_EQ(WEXITSTATUS(status), 143);
  const std::string log = read(dir / "part.log");
  EXPECT_NE(log.find("enskog run --resume " + part.string()), std::string::npos) << log;
  ASSERT_TRUE(fs::exists(part / "checkpoint.bin"));
  ASSERT_FALSE(fs::exists(part / "summary.json"));
  // Rows written after the checkpoint (here: made up) are cut off on resume.
  std::ofstream(part / "timeseries.csv", std::ios::app) << "999.0,1,1,1,1\n";
  ASSERT_EQ(run({"run", config.string(), "--set", "run.checkpoint_interval=0", "--resume", part.string(), "--quiet"},
                dir / "resume.log", &text),
            0)
      << text;
  EXPECT_EQ(read(dir / "full" / "timeseries.csv"), read(part / "timeseries.csv"));
  // The summaries differ only in performance and in the checkpoint setting they record.
  auto a = nlohmann::json::parse(read(dir / "full" / "summary.json"));
  auto b = nlohmann::json::parse(read(part / "summary.json"));
  for (auto* s : {&a, &b}) {
    s->erase("performance");
    (*s)["parameters"]["run"].erase("checkpoint_interval");
  }
  EXPECT_EQ(a.dump(1), b.dump(1));
  fs::remove_all(dir);
}

}  // namespace
