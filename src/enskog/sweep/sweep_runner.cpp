#include "enskog/sweep/sweep_runner.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <fstream>
#include <mutex>
#include <numbers>
#include <optional>
#include <sstream>
#include <thread>

#include "enskog/app/run_checkpoint.hpp"
#include "enskog/app/run_simulation.hpp"
#include "enskog/core/error.hpp"
#include "enskog/core/units.hpp"
#include "enskog/core/version.hpp"
#include "enskog/serial/atomic_file.hpp"
#include "enskog/theory/collision_rate.hpp"
#include "enskog/theory/radial_distribution.hpp"
#include "enskog/theory/transport.hpp"

namespace enskog {

namespace {

using Status = PointOutcome::Status;
using Clock = std::chrono::steady_clock;

// Relative cost of a point, for scheduling the longest first and for a first ETA; the
// constants are this code's rough speeds (particle-steps/s soft, collisions/s hard).
double estimated_seconds(const RunConfig& c) {
  const double n = static_cast<double>(c.system.n_particles);
  if (c.hard()) {
    const double phi = c.system.phi;
    const double omega =
        theory::enskog_collision_frequency(theory::number_density(phi, units::diameter), units::diameter, units::mass,
                                           c.drive.temperature, theory::carnahan_starling_g0(phi));
    return 0.5 * n * omega * (c.run.equilibration_time + c.run.time) / 1.0e6;
  }
  const double steps = static_cast<double>(c.run.equilibration_steps + c.run.steps);
  return n * steps * (1.0 + 2.0 * c.system.phi) / 1.5e8 / static_cast<double>(std::max<std::int64_t>(1, c.run.threads));
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string format_duration(double seconds) {
  const auto s = static_cast<long>(std::lround(std::max(0.0, seconds)));
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

// An flock(2) on a file, held for the object's lifetime. The sweep holds OUT/.lock
// (exclusive for a whole sweep, shared for a shard, so that shards run side by side but
// never beside a whole sweep), each sharded point OUT/.locks/<name>, and a writer of
// results.csv OUT/.results.lock.
class FileLock {
 public:
  enum class Mode { exclusive, shared };
  // Blocks until the lock is free if wait, else returns an unlocked object at once.
  FileLock(const std::filesystem::path& path, Mode mode, bool wait) {
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw Error("cannot create " + path.string());
    const int operation = (mode == Mode::exclusive ? LOCK_EX : LOCK_SH) | (wait ? 0 : LOCK_NB);
    if (::flock(fd_, operation) != 0) {
      ::close(fd_);
      fd_ = -1;
    }
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  ~FileLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  [[nodiscard]] bool held() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

// The summary of a point that finished in its directory with exactly its config.
std::optional<nlohmann::json> finished_summary(const std::filesystem::path& dir, const RunConfig& config) {
  const auto summary_file = dir / "summary.json";
  if (!std::filesystem::exists(summary_file)) return std::nullopt;
  if (read_text(dir / "config.toml") != resolved_config_text(config)) return std::nullopt;
  try {
    return nlohmann::json::parse(read_text(summary_file));
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // written atomically, so only a foreign file gets here
  }
}

nlohmann::json sweep_description(const SweepSpec& spec) {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : spec.points) {
    nlohmann::json values = nlohmann::json::object();
    for (const auto& [key, text] : p.values) values[key] = text;
    points.push_back({{"name", p.name}, {"values", values}});
  }
  return {{"sweep", spec.name}, {"code_version", git_version}, {"points", points}};
}

// Whether a directory entry is one that a sweep writes (shards starting at once in one
// directory see each other's first files before sweep.json exists).
bool sweep_entry(const std::string& name) {
  for (const char* known : {"sweep.json", ".lock", ".locks", ".results.lock", "results.csv", "points"}) {
    if (name == known || name.starts_with(std::string(known) + ".tmp.")) return true;
  }
  return false;
}

// An existing output directory must hold a sweep (sweep.json) or only a sweep's files
// unless forced.
void prepare_sweep_directory(const std::filesystem::path& dir, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(dir, ec) && !fs::exists(dir / "sweep.json") && !force) {
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      if (!sweep_entry(entry.path().filename().string())) {
        throw Error("output directory '" + dir.string() +
                    "' is not empty and holds no sweep; use --force to write into it or --out elsewhere");
      }
    }
  }
  prepare_output_directory(dir, true);
  fs::create_directories(dir / "points", ec);
  if (ec) throw Error("cannot create '" + (dir / "points").string() + "': " + ec.message());
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c == '\n' ? ' ' : c;
  }
  return quoted + "\"";
}

std::string number(const nlohmann::json& j) {
  if (j.is_number_integer()) return std::to_string(j.get<long long>());
  if (j.is_number()) return fmt::format("{:.10g}", j.get<double>());
  if (j.is_string()) return j.get<std::string>();
  if (j.is_boolean()) return j.get<bool>() ? "true" : "false";
  return "";
}

// summary[a][b]... or null when absent.
nlohmann::json lookup(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* node = &j;
  for (const char* key : path) {
    if (!node->is_object() || !node->contains(key)) return nullptr;
    node = &(*node)[key];
  }
  return *node;
}

// Whether dir holds an intact checkpoint of this config (of this version).
bool resumable(const std::filesystem::path& dir, const RunConfig& config) {
  if (!resume_possible(dir)) return false;
  try {
    (void)open_run_checkpoint(dir, config);
    return true;
  } catch (const Error&) {
    return false;
  }
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard shard;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    shard.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("index");
    const std::string count = text.substr(slash + 1);
    shard.count = std::stoi(count, &used);
    if (used != count.size()) throw std::invalid_argument("count");
  } catch (const std::logic_error&) {
    throw Error("--shard = '" + text + "': expected i/n, the shard i (0 <= i < n) of n");
  }
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count) {
    throw Error("--shard = '" + text + "': the shard index must lie in [0, n) and n >= 1");
  }
  return shard;
}

std::filesystem::path point_directory(const std::filesystem::path& out_dir, const SweepPoint& point) {
  return out_dir / "points" / point.name;
}

std::string results_table(const SweepSpec& spec, const std::vector<PointOutcome>& outcomes) {
  // Fixed parameter columns (from each point's resolved parameters), then any other
  // varied key, then the measured means with their standard errors.
  struct Column {
    std::string name;
    std::array<const char*, 2> path;
  };
  const std::vector<Column> parameters = {
      {"model", {"system", "model"}}, {"N", {"system", "n_particles"}},  {"phi", {"system", "phi"}},
      {"init", {"system", "init"}},   {"e", {"contact", "restitution"}}, {"K", {"contact", "stiffness"}},
      {"A", {"contact", "hamaker"}},  {"driver", {"drive", "kind"}},     {"T_target", {"drive", "temperature"}},
      {"seed", {"run", "seed"}},
  };
  const std::vector<std::string> fixed_keys = {
      "system.model",      "system.n_particles", "system.phi", "system.init",       "contact.restitution",
      "contact.stiffness", "contact.hamaker",    "drive.kind", "drive.temperature", "run.seed"};
  std::vector<std::string> extra;
  for (const auto& key : spec.varied_keys) {
    if (std::find(fixed_keys.begin(), fixed_keys.end(), key) == fixed_keys.end()) extra.push_back(key);
  }
  const std::vector<std::pair<std::string, const char*>> estimates = {
      {"y", "y"}, {"y_contact", "y_contact"}, {"y3", "y_cohesive"}, {"T", "T"}, {"contacts", "contacts"}};

  std::string out = "point,status";
  for (const auto& c : parameters) out += "," + c.name;
  for (const auto& k : extra) out += "," + k;
  for (const auto& [name, key] : estimates) out += "," + name + "," + name + "_err";
  out += ",mean_free_time,driver_amplitude,wall_seconds,error\n";

  auto field = [&out](const std::string& text) {
    out.push_back(',');
    out.append(csv_field(text));
  };
  for (const auto& o : outcomes) {
    if (o.status == Status::pending) continue;
    const bool ok = o.status != Status::failed;
    const nlohmann::json params = toml_to_json(o.point->config.to_toml());
    out.append(csv_field(o.point->name));
    field(ok ? "ok" : "failed");
    for (const auto& c : parameters) field(number(lookup(params, {c.path[0], c.path[1]})));
    for (const auto& k : extra) {
      std::string text;
      for (const auto& [key, value] : o.point->values) {
        if (key == k) text = value;
      }
      text.erase(std::remove(text.begin(), text.end(), '"'), text.end());
      field(text);
    }
    auto measured = [&](std::initializer_list<const char*> path) { field(ok ? number(lookup(o.summary, path)) : ""); };
    for (const auto& [name, key] : estimates) {
      measured({key, "mean"});
      measured({key, "stderr"});
    }
    measured({"collision_statistics", "mean_free_time"});
    measured({"driver", "amplitude"});
    measured({"performance", "wall_seconds"});
    field(o.error);
    out.push_back('\n');
  }
  return out;
}

void write_results(const SweepSpec& spec, const std::filesystem::path& out_dir, std::vector<PointOutcome>& outcomes) {
  const FileLock lock(out_dir / ".results.lock", FileLock::Mode::exclusive, true);
  for (auto& o : outcomes) {
    if (o.status != Status::pending) continue;
    if (auto summary = finished_summary(o.dir, o.point->config)) {
      o.status = Status::skipped;
      o.summary = std::move(*summary);
    }
  }
  write_file_atomically(out_dir / "results.csv", results_table(spec, outcomes));
}

void prepare_sweep(const SweepSpec& spec, const std::filesystem::path& out_dir, bool force) {
  prepare_sweep_directory(out_dir, force);
  write_file_atomically(out_dir / "sweep.json", sweep_description(spec).dump(2) + "\n");
}

SweepResult run_sweep(const SweepSpec& spec, const SweepOptions& options) {
  namespace fs = std::filesystem;
  const Shard shard = options.shard;
  prepare_sweep_directory(options.out_dir, options.force);
  const FileLock lock(options.out_dir / ".lock", shard.whole() ? FileLock::Mode::exclusive : FileLock::Mode::shared,
                      false);
  if (!lock.held()) {
    throw Error("sweep directory '" + options.out_dir.string() + "' is in use by another enskog sweep" +
                (shard.whole() ? "" : " that is not a shard"));
  }
  if (!shard.whole()) fs::create_directories(options.out_dir / ".locks");
  write_file_atomically(options.out_dir / "sweep.json", sweep_description(spec).dump(2) + "\n");

  SweepResult result;
  result.points.resize(spec.points.size());
  std::vector<std::size_t> to_run;
  for (std::size_t i = 0; i < spec.points.size(); ++i) {
    auto& o = result.points[i];
    o.point = &spec.points[i];
    o.dir = point_directory(options.out_dir, spec.points[i]);
    const bool owned = shard.owns(i);
    if (auto summary = finished_summary(o.dir, o.point->config)) {
      o.status = Status::skipped;
      o.summary = std::move(*summary);
      if (owned) ++result.skipped;
      continue;
    }
    if (!owned) continue;  // another shard's, not finished yet
    ++result.owned;
    if (fs::exists(o.dir / "summary.json")) {
      if (!options.force) {
        throw Error("sweep point '" + o.point->name + "' in '" + o.dir.string() +
                    "' was run with another config; use --force to redo it, or --out elsewhere");
      }
      fs::remove(o.dir / "summary.json");
    }
    to_run.push_back(i);
  }
  std::stable_sort(to_run.begin(), to_run.end(), [&](std::size_t a, std::size_t b) {
    return estimated_seconds(spec.points[a].config) > estimated_seconds(spec.points[b].config);
  });

  int threads_per_point = 1;
  for (const std::size_t i : to_run) {
    threads_per_point = std::max(threads_per_point, static_cast<int>(spec.points[i].config.run.threads));
  }
  int workers = options.parallel > 0 ? options.parallel : spec.parallel;
  const int cores = options.cores > 0 ? options.cores : static_cast<int>(std::thread::hardware_concurrency());
  if (workers <= 0) workers = std::max(1, cores / threads_per_point);
  workers = std::max(1, std::min<int>(workers, static_cast<int>(to_run.size())));

  double estimate_total = 0.0;
  for (const std::size_t i : to_run) estimate_total += estimated_seconds(spec.points[i].config);

  std::mutex mutex;
  std::condition_variable changed;
  std::size_t next = 0;
  int running = 0;
  int completed = 0;
  double estimate_done = 0.0;
  const auto start = Clock::now();
  result.owned += result.skipped;
  const int total = result.owned;

  auto write_results = [&] {  // caller holds the mutex
    if (shard.whole()) {
      write_file_atomically(options.out_dir / "results.csv", results_table(spec, result.points));
    } else {
      enskog::write_results(spec, options.out_dir, result.points);
    }
  };
  auto eta = [&] {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if (estimate_done <= 0.0) return estimate_total / workers;
    return elapsed * (estimate_total - estimate_done) / estimate_done;
  };

  {
    const std::scoped_lock guard(mutex);
    write_results();
  }
  if (options.log && result.skipped > 0) {
    fmt::print(stderr, "sweep {}: {} of {} points already finished in {}\n", spec.name, result.skipped, total,
               options.out_dir.string());
  }

  auto worker = [&] {
    for (;;) {
      std::size_t index = 0;
      {
        const std::scoped_lock guard(mutex);
        if (next >= to_run.size()) return;
        index = to_run[next++];
        ++running;
      }
      auto& o = result.points[index];
      const auto t0 = Clock::now();
      // A shard runs a point only under its lock; one held elsewhere is left to its
      // holder, and one that finished meanwhile is taken as it is.
      std::optional<FileLock> point_lock;
      if (!shard.whole()) {
        point_lock.emplace(options.out_dir / ".locks" / o.point->name, FileLock::Mode::exclusive, false);
        std::optional<nlohmann::json> done_elsewhere;
        if (point_lock->held()) done_elsewhere = finished_summary(o.dir, o.point->config);
        if (!point_lock->held() || done_elsewhere) {
          const std::scoped_lock guard(mutex);
          --running;
          ++completed;
          estimate_done += estimated_seconds(o.point->config);
          if (done_elsewhere) {
            o.status = Status::skipped;
            o.summary = std::move(*done_elsewhere);
            ++result.skipped;
          } else {
            ++result.elsewhere;
          }
          changed.notify_all();
          continue;
        }
      }
      nlohmann::json summary;
      std::string error;
      try {
        fs::remove(o.dir / "error.txt");
        RunOptions run_options;
        run_options.out_dir = o.dir;
        run_options.force = true;  // the point's own directory: an unfinished run is redone
        // An interrupted point continues from its checkpoint (the result is the same as
        // an uninterrupted run); one that cannot be resumed starts again.
        run_options.resume = resumable(o.dir, o.point->config);
        summary = run_simulation(o.point->config, run_options);
      } catch (const std::exception& e) {
        error = e.what();
        try {
          fs::create_directories(o.dir);
          write_file_atomically(o.dir / "error.txt", error + "\n");
        } catch (const std::exception&) {
          // the message stays in results.csv
        }
      }
      const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
      const std::scoped_lock guard(mutex);
      --running;
      ++completed;
      estimate_done += estimated_seconds(o.point->config);
      if (error.empty()) {
        o.status = Status::finished;
        o.summary = std::move(summary);
        ++result.finished;
      } else {
        o.status = Status::failed;
        o.error = error;
        ++result.failed;
      }
      write_results();
      if (options.log) {
        const int done = result.skipped + result.finished + result.failed + result.elsewhere;
        if (options.progress) fmt::print(stderr, "\r\033[K");
        if (error.empty()) {
          fmt::print(stderr, "[{}/{}] {} {}: y = {:.5g} +- {:.2g} ({:.1f} s; ETA {})\n", done, total, spec.name,
                     o.point->name, o.summary["y"]["mean"].get<double>(), o.summary["y"]["stderr"].get<double>(),
                     seconds, format_duration(eta()));
        } else {
          fmt::print(stderr, "[{}/{}] {} {}: FAILED: {}\n", done, total, spec.name, o.point->name, error);
        }
      }
      changed.notify_all();
    }
  };

  std::vector<std::jthread> pool;
  pool.reserve(static_cast<std::size_t>(workers));
  for (int w = 0; w < workers; ++w) pool.emplace_back(worker);
  {
    std::unique_lock guard(mutex);
    while (completed < static_cast<int>(to_run.size())) {
      changed.wait_for(guard, std::chrono::seconds(1));
      if (options.progress) {
        const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
        fmt::print(stderr, "\r\033[Ksweep {}: {}/{} done ({} failed), {} running; {} elapsed, ETA {}", spec.name,
                   result.skipped + result.finished + result.failed + result.elsewhere, total, result.failed, running,
                   format_duration(elapsed), format_duration(eta()));
        std::fflush(stderr);
      }
    }
  }
  pool.clear();
  if (options.progress) fmt::print(stderr, "\r\033[K");
  return result;
}

}  // namespace enskog
