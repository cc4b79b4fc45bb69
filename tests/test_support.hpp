// Shared helpers of the test suites: reading files and the reference tables in
// reference/, scratch directories, and running the enskog executable.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace enskog::testing {

// The whole content of a file ("" if it cannot be read).
inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The scratch root of this test process, temp/enskog_tests_<pid> (the pid keeps parallel
// ctest processes apart): every test's files go under it, and it is removed when the
// process exits, so a test run leaves nothing behind. A forked child that ends with
// _exit() leaves it to its parent.
class ScratchRoot {
 public:
  ScratchRoot() : path_(std::filesystem::temp_directory_path() / ("enskog_tests_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ScratchRoot(const ScratchRoot&) = delete;
  ScratchRoot& operator=(const ScratchRoot&) = delete;
  ~ScratchRoot() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline const std::filesystem::path& scratch_root() {
  static const ScratchRoot root;
  return root.path();
}

// An empty scratch directory, enskog_<name> under the scratch root.
inline std::filesystem::path fresh_test_dir(const std::string& name) {
  const auto dir = scratch_root() / ("enskog_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

#ifdef ENSKOG_BINARY
// Runs the enskog executable with args (through the shell) with stdout and stderr into
// log; returns its exit status (128 + the signal if one killed it) and, with output, the
// log's text.
inline int run_enskog(const std::string& args, const std::filesystem::path& log, std::string* output = nullptr) {
  const int status = std::system((std::string(ENSKOG_BINARY) + " " + args + " > '" + log.string() + "' 2>&1").c_str());
  if (output != nullptr) *output = read_text(log.string());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}
// The same with a log in the temporary directory, one per test process.
inline int run_enskog(const std::string& args, std::string* output = nullptr) {
  return run_enskog(args, scratch_root() / "enskog_test.log", output);
}
#endif

// A CSV reference table: column name -> values.
class ReferenceTable {
 public:
  explicit ReferenceTable(const std::string& file) {
    const std::string path = std::string(ENSKOG_REFERENCE_DIR) + "/" + file;
    std::ifstream in(path);
    if (!in) throw std::runtime_error("missing reference table " + path);
    std::string line;
    std::getline(in, line);
    strip_cr(line);
    std::stringstream header(line);
    for (std::string name; std::getline(header, name, ',');) names_.push_back(name);
    while (std::getline(in, line)) {
      strip_cr(line);
      if (line.empty()) continue;
      std::stringstream row(line);
      std::size_t k = 0;
      for (std::string cell; std::getline(row, cell, ',') && k < names_.size(); ++k) {
        columns_[names_[k]].push_back(std::stod(cell));
      }
    }
  }
  [[nodiscard]] const std::vector<double>& column(const std::string& name) const { return columns_.at(name); }
  // The value of column `name` in the row where column `key` equals `at` (to 1e-9).
  [[nodiscard]] double lookup(const std::string& key, double at, const std::string& name) const {
    const auto& keys = column(key);
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (std::abs(keys[i] - at) < 1e-9) return column(name)[i];
    }
    throw std::runtime_error("no row " + key + " = " + std::to_string(at));
  }
  // The same with two key columns.
  [[nodiscard]] double lookup(const std::string& k1, double a1, const std::string& k2, double a2,
                              const std::string& name) const {
    const auto& c1 = column(k1);
    const auto& c2 = column(k2);
    for (std::size_t i = 0; i < c1.size(); ++i) {
      if (std::abs(c1[i] - a1) < 1e-9 && std::abs(c2[i] - a2) < 1e-9) return column(name)[i];
    }
    throw std::runtime_error("no row");
  }

 private:
  static void strip_cr(std::string& line) {
    if (!line.empty() && line.back() == '\r') line.pop_back();  // some tables have CRLF endings
  }
  std::vector<std::string> names_;
  std::map<std::string, std::vector<double>> columns_;
};

}  // namespace enskog::testing
