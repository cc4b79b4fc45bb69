// The fuzz corpora (fuzz/corpus/<target>/) as regression tests: every input, through the
// same entry function as its libFuzzer target (fuzz/fuzz_entry.hpp), ends normally or in
// enskog::Error / toml::parse_error, never in another exception (and, under the asan and
// ubsan presets, never in a sanitizer report).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "../../fuzz/fuzz_entry.hpp"
#include "../test_support.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> corpus(const std::string& target) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(fs::path(ENSKOG_SOURCE_DIR) / "fuzz" / "corpus" / target)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Feeds every corpus file of target to entry; returns how many there were.
std::size_t feed(const std::string& target, const std::function<void(const std::string&)>& entry) {
  const auto files = corpus(target);
  for (const auto& file : files) {
    const std::string data = bytes_of(file);
    try {
      entry(data);
    } catch (const enskog::Error&) {
    } catch (const toml::parse_error&) {
    } catch (const std::exception& e) {
      ADD_FAILURE() << file << ": " << e.what();
    } catch (...) {
      ADD_FAILURE() << file << ": a non-standard exception";
    }
  }
  return files.size();
}

TEST(FuzzCorpus, ConfigInputsGiveOnlyEnskogErrors) {
  EXPECT_GE(feed("config", [](const std::string& d) { enskog::fuzz::config_entry(d); }), 10U);
}

TEST(FuzzCorpus, SweepInputsGiveOnlyEnskogErrors) {
  const std::string examples = std::string(ENSKOG_SOURCE_DIR) + "/examples";
  EXPECT_GE(feed("sweep", [&](const std::string& d) { enskog::fuzz::sweep_entry(d, examples); }), 5U);
}

TEST(FuzzCorpus, CheckpointInputsGiveOnlyEnskogErrors) {
  const fs::path dir = enskog::testing::scratch_root() / "enskog_fuzz_corpus";
  EXPECT_GE(feed("checkpoint", [&](const std::string& d) { enskog::fuzz::checkpoint_entry(d, dir); }), 5U);
  fs::remove_all(dir);
}

}  // namespace
