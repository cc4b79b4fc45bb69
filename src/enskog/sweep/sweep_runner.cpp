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
#include <sstream>
#include <thread>

#include "enskog/app/run_checkpoint.hpp"
#include "enskog/app/run_simulation.hpp"
#include "enskog/core/error.hpp"
#include "enskog/core/version.hpp"
#include "enskog/io/atomic_file.hpp"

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
    const double g0 = (1.0 - 0.5 * phi) / std::pow(1.0 - phi, 3);
    const double number_density = phi / (std::numbers::pi / 6.0 * 8.0);  // d = 2
    const double omega = 4.0 * number_density * 4.0 * g0 * std::sqrt(std::numbers::pi * c.drive.temperature / 4.18879);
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

// Holds an exclusive lock on OUT/.lock for the lifetime of the sweep, so that two sweeps
// never write the same directory.
class DirectoryLock {
 public:
  explicit DirectoryLock(const std::filesystem::path& dir) {
    const auto path = dir / ".lock";
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT, 0644);
    if (fd_ < 0) throw Error("cannot create " + path.string());
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw Error("sweep directory '" + dir.string() + "' is in use by another enskog sweep");
    }
  }
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;
  ~DirectoryLock() { ::close(fd_); }

 private:
  int fd_ = -1;
};

nlohmann::json sweep_description(const SweepSpec& spec) {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : spec.points) {
    nlohmann::json values = nlohmann::json::object();
    for (const auto& [key, text] : p.values) values[key] = text;
    points.push_back({{"name", p.name}, {"values", values}});
  }
  return {{"sweep", spec.name}, {"code_version", git_version}, {"points", points}};
}

// An existing output directory must be empty or a sweep's (sweep.json) unless forced.
void prepare_sweep_directory(const std::filesystem::path& dir, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec) && fs::is_directory(dir, ec) && !fs::is_empty(dir, ec) && !fs::exists(dir / "sweep.json") &&
      !force) {
    throw Error("output directory '" + dir.string() +
                "' is not empty and holds no sweep; use --force to write into it or --out elsewhere");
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

SweepResult run_sweep(const SweepSpec& spec, const SweepOptions& options) {
  namespace fs = std::filesystem;
  prepare_sweep_directory(options.out_dir, options.force);
  const DirectoryLock lock(options.out_dir);
  write_file_atomically(options.out_dir / "sweep.json", sweep_description(spec).dump(2) + "\n");

  SweepResult result;
  result.points.resize(spec.points.size());
  std::vector<std::size_t> to_run;
  for (std::size_t i = 0; i < spec.points.size(); ++i) {
    auto& o = result.points[i];
    o.point = &spec.points[i];
    o.dir = point_directory(options.out_dir, spec.points[i]);
    const auto summary_file = o.dir / "summary.json";
    if (fs::exists(summary_file)) {
      if (read_text(o.dir / "config.toml") == resolved_config_text(o.point->config)) {
        o.status = Status::skipped;
        o.summary = nlohmann::json::parse(read_text(summary_file));
        ++result.skipped;
        continue;
      }
      if (!options.force) {
        throw Error("sweep point '" + o.point->name + "' in '" + o.dir.string() +
                    "' was run with another config; use --force to redo it, or --out elsewhere");
      }
      fs::remove(summary_file);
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
  if (workers <= 0) workers = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / threads_per_point);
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
  const auto total = static_cast<int>(spec.points.size());

  auto write_results = [&] {  // caller holds the mutex
    write_file_atomically(options.out_dir / "results.csv", results_table(spec, result.points));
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
        const int done = result.skipped + result.finished + result.failed;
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
                   result.skipped + result.finished + result.failed, total, result.failed, running,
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
