// enskog.Config (a validated RunConfig), enskog.run and its Result.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <future>
#include <optional>
#include <sstream>

#include "bindings.hpp"
#include "convert.hpp"
#include "enskog/app/interrupt.hpp"
#include "enskog/app/run_simulation.hpp"
#include "enskog/config/run_config.hpp"
#include "enskog/core/error.hpp"

namespace enskog::python {

namespace {

namespace fs = std::filesystem;
using Overrides = std::vector<std::string>;

// An init file named relative to the current directory, made absolute (load_run_config
// does the same relative to the config file), so that the run's config.toml, read again
// on resume from another directory, names the same file.
RunConfig with_absolute_init_file(RunConfig config) {
  if (config.system.init == "file" && fs::path(config.system.init_file).is_relative()) {
    config.system.init_file = fs::absolute(config.system.init_file).lexically_normal().string();
  }
  return config;
}

RunConfig config_from_dict(const py::dict& dict, const Overrides& overrides) {
  return with_absolute_init_file(parse_run_config(dict_to_toml(dict), overrides));
}

RunConfig config_from_toml(const std::string& text, const Overrides& overrides) {
  toml::table table;
  try {
    table = toml::parse(text);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << "config text: " << e.description() << " (line " << e.source().begin.line << ")";
    throw Error(s.str());
  }
  return with_absolute_init_file(parse_run_config(std::move(table), overrides));
}

std::string toml_text(const RunConfig& config) {
  std::ostringstream s;
  s << config.to_toml() << "\n";
  return s.str();
}

// What enskog.run accepts as its config: a Config, a dict, or the path of a TOML file.
RunConfig to_config(const py::handle config, const Overrides& overrides) {
  if (py::isinstance<RunConfig>(config)) {
    const auto& c = config.cast<const RunConfig&>();
    return overrides.empty() ? c : parse_run_config(c.to_toml(), overrides);
  }
  if (py::isinstance<py::dict>(config)) return config_from_dict(config.cast<py::dict>(), overrides);
  if (py::isinstance<py::str>(config) || py::hasattr(config, "__fspath__")) {
    return load_run_config(config.cast<fs::path>(), overrides);
  }
  throw py::type_error("enskog.run: config must be an enskog.Config, a dict or the path of a TOML file, not " +
                       py::repr(py::type::of(config)).cast<std::string>());
}

struct Result {
  fs::path out_dir;
  RunConfig config;
  py::dict summary;
  py::dict timeseries;
};

Result load_result(const fs::path& dir) {
  const fs::path summary_path = dir / "summary.json";
  if (!fs::exists(summary_path)) {
    throw Error("'" + dir.string() + "' has no summary.json (not the directory of a finished enskog run)");
  }
  Result r;
  r.out_dir = dir;
  r.config = load_run_config(dir / "config.toml");
  std::ifstream in(summary_path);
  const auto json = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded()) throw Error("'" + summary_path.string() + "' is not valid JSON");
  r.summary = json_to_python(json).cast<py::dict>();
  r.timeseries = read_csv_columns(dir / "timeseries.csv");
  return r;
}

// Runs the simulation on a thread of its own while this (the Python) thread waits with
// the GIL released, looking every 0.1 s for a signal Python has received: Ctrl-C then
// stops the run at its next sample with a checkpoint written, as SIGINT does for
// `enskog run`, and raises KeyboardInterrupt here.
void run_interruptibly(const RunConfig& config, const RunOptions& options) {
  auto task = std::async(std::launch::async, [&] { (void)run_simulation(config, options); });
  std::optional<py::error_already_set> pending;
  for (;;) {
    bool done = false;
    {
      py::gil_scoped_release release;
      done = task.wait_for(std::chrono::milliseconds(100)) == std::future_status::ready;
    }
    if (done) break;
    if (PyErr_CheckSignals() != 0) {
      pending.emplace();  // takes the exception the signal handler raised
      // Runs on other threads see it too and stop with an enskog.Error.
      request_interrupt(SIGINT);
      py::gil_scoped_release release;
      task.wait();
      clear_interrupt();
      break;
    }
  }
  try {
    task.get();
  } catch (const RunInterrupted&) {
    if (!pending) throw;
    py::module_::import("sys").attr("stderr").attr("write")(
        "enskog: interrupted; checkpoint written to " + (options.out_dir / "checkpoint.bin").string() +
        "\ncontinue with: enskog.run(out_dir=" + py::repr(py::str(options.out_dir.string())).cast<std::string>() +
        ", resume=True)\n");
  }
  if (pending) throw *pending;
}

Result run(const py::object& config_arg, const std::optional<fs::path>& out_dir_arg, const Overrides& overrides,
           bool force, bool resume, bool progress) {
  RunOptions options;
  options.force = force;
  options.resume = resume;
  options.progress = progress;
  if (resume && !out_dir_arg) throw Error("resume=True needs out_dir, the directory of the run to continue");
  if (out_dir_arg) options.out_dir = fs::absolute(*out_dir_arg);
  // The config is checked before a temporary directory is made for it.
  RunConfig config;
  if (!config_arg.is_none()) {
    config = to_config(config_arg, overrides);
  } else if (resume) {
    if (!overrides.empty()) throw Error("overrides with resume=True need the config as well (it must match)");
    config = load_run_config(options.out_dir / "config.toml");
  } else {
    throw Error("enskog.run needs a config (an enskog.Config, a dict or a TOML file)");
  }
  if (!out_dir_arg) {
    const auto dir = py::module_::import("tempfile").attr("mkdtemp")(py::arg("prefix") = "enskog-run-");
    options.out_dir = dir.cast<fs::path>();
  }
  run_interruptibly(config, options);
  return load_result(options.out_dir);
}

// Python's repr of a float (0.3, 1.0), so that the repr reads as the dict values do.
std::string float_repr(double v) { return py::repr(py::float_(v)).cast<std::string>(); }

std::string config_repr(const RunConfig& c) {
  std::ostringstream s;
  s << "enskog.Config(model='" << c.system.model << "', n_particles=" << c.system.n_particles
    << ", phi=" << float_repr(c.system.phi) << ", restitution=" << float_repr(c.contact.restitution) << ", drive='"
    << c.drive.kind << "', seed=" << c.run.seed << ")";
  return s.str();
}

}  // namespace

void bind_run(py::module_& m) {
  py::class_<RunConfig>(m, "Config", R"doc(
A validated run configuration: every key known, of the right type and in range, with
the defaults filled in (those of `enskog run`, listed in docs/config.md). Build one with
Config.from_dict({"system": {"phi": 0.3}, ...}), Config.load(path) or
Config.from_toml(text); Config() is all defaults. Bad input raises enskog.Error naming
the key and what is allowed.)doc")
      .def(py::init([](const std::optional<py::dict>& d, const Overrides& overrides) {
             return config_from_dict(d ? *d : py::dict(), overrides);
           }),
           py::arg("d") = py::none(), py::kw_only(), py::arg("overrides") = Overrides{},
           "The same as Config.from_dict(d or {}, overrides).")
      .def_static("from_dict", &config_from_dict, py::arg("d"), py::arg("overrides") = Overrides{},
                  R"doc(A config from nested dicts, one per section: {"system": {"model": "hard", "phi": 0.3},
"run": {"time": 50.0}}. Values are bool, int, float, str, lists of numbers; a None value
means the key's default. overrides: ["section.key=value", ...] applied after d, as
`enskog run --set`. An init file given relative is taken relative to the current directory.)doc")
      .def_static("load", &load_run_config, py::arg("path"), py::arg("overrides") = Overrides{},
                  "A config from a TOML file (as `enskog run CONFIG --set ...`); an init file is relative to it.")
      .def_static("from_toml", &config_from_toml, py::arg("text"), py::arg("overrides") = Overrides{},
                  "A config from TOML text.")
      .def(
          "to_dict", [](const RunConfig& c) { return toml_to_dict(c.to_toml()); },
          "Every setting, defaults filled in, as nested dicts (Config.from_dict reads it back).")
      .def("toml", &toml_text, "Every setting as TOML text, as a run's config.toml.")
      .def_property_readonly(
          "model", [](const RunConfig& c) { return c.system.model; }, "\"soft\" or \"hard\".")
      .def("__eq__", [](const RunConfig& a, const RunConfig& b) { return toml_text(a) == toml_text(b); })
      .def("__repr__", &config_repr)
      .def(py::pickle([](const RunConfig& c) { return toml_text(c); },
                      [](const std::string& text) { return config_from_toml(text, {}); }));

  py::class_<Result>(m, "Result", R"doc(
A finished run: its output directory, config, summary (summary.json as a dict: "y", "T",
... each {"mean", "stderr", "block_length_samples", "blocks", "samples"}) and time series
(timeseries.csv as {column: float64 array}, one row per sample, equilibration included).)doc")
      .def_readonly("out_dir", &Result::out_dir, "The output directory (pathlib.Path).")
      .def_readonly("config", &Result::config, "The resolved config (the directory's config.toml).")
      .def_readonly("summary", &Result::summary)
      .def_readonly("timeseries", &Result::timeseries)
      .def_static("load", &load_result, py::arg("out_dir"), "The Result of a finished run's directory.")
      .def(
          "read_csv", [](const Result& r, const std::string& name) { return read_csv_columns(r.out_dir / name); },
          py::arg("name"), "Another CSV of the run (\"rdf.csv\", \"velocity_histograms.csv\") as {column: array}.")
      .def("__repr__", [](const Result& r) {
        std::ostringstream s;
        s << "enskog.Result(out_dir='" << r.out_dir.string() << "'";
        if (r.summary.contains("y")) {
          const auto y = r.summary["y"];
          s << ", y=" << py::str(y["mean"]).cast<std::string>() << " +- " << py::str(y["stderr"]).cast<std::string>();
        }
        s << ")";
        return s.str();
      });

  m.def("run", &run, py::arg("config") = py::none(), py::arg("out_dir") = py::none(), py::kw_only(),
        py::arg("overrides") = Overrides{}, py::arg("force") = false, py::arg("resume") = false,
        py::arg("progress") = false,
        R"doc(Runs one simulation (as `enskog run`) and returns its Result.

config: an enskog.Config, a dict (Config.from_dict) or the path of a TOML file;
overrides: ["section.key=value", ...] applied to it. out_dir: the output directory; if
omitted a fresh temporary one (tempfile.mkdtemp, left in place: Result.out_dir). A
non-empty out_dir is refused unless force. resume: continue the run in out_dir from its
checkpoint (config may then be omitted). progress: a progress line on stderr.
The GIL is released while the simulation runs. Ctrl-C (KeyboardInterrupt) stops it at
the next sample with a checkpoint written, to continue with resume=True.)doc");

  m.def("read_csv", &read_csv_columns, py::arg("path"),
        "A CSV file with a header line as {column: float64 array} (non-numeric cells: NaN).");
}

}  // namespace enskog::python
