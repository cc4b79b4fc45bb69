// An output directory is never overwritten without --force, and one that cannot be
// made is an error before any work starts.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "../test_support.hpp"

namespace {

namespace fs = std::filesystem;

int run(const fs::path& dir, const std::string& out_and_flags, std::string& log) {
  const std::string config = std::string(ENSKOG_SOURCE_DIR) + "/examples/quick_elastic.toml";
  return enskog::testing::run_enskog(
      "run " + config + " --quiet --set run.steps=200 --set run.equilibration_steps=0 --out " + out_and_flags,
      dir / "log.txt", &log);
}

fs::path fresh(const std::string& name) {
  const fs::path dir = enskog::testing::scratch_root() / ("enskog_output_dir_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(OutputDirectory, NonEmptyIsRefusedWithoutForceAndLeftAsItWas) {
  const fs::path dir = fresh("nonempty");
  fs::create_directories(dir / "out");
  std::ofstream(dir / "out" / "keep.txt") << "mine\n";
  std::string log;
  EXPECT_EQ(run(dir, (dir / "out").string(), log), 2) << log;
  EXPECT_NE(log.find("is not empty; use --force"), std::string::npos) << log;
  EXPECT_EQ(enskog::testing::read_text((dir / "out" / "keep.txt").string()), "mine\n");
  EXPECT_FALSE(fs::exists(dir / "out" / "config.toml"));
  EXPECT_EQ(run(dir, (dir / "out").string() + " --force", log), 0) << log;
  EXPECT_TRUE(fs::exists(dir / "out" / "summary.json"));
}

TEST(OutputDirectory, AFileInTheWayIsAnErrorBeforeAnyWork) {
  const fs::path dir = fresh("file");
  std::ofstream(dir / "plain") << "x\n";
  std::string log;
  EXPECT_EQ(run(dir, (dir / "plain").string(), log), 2) << log;
  EXPECT_NE(log.find("is not a directory"), std::string::npos) << log;
  EXPECT_EQ(run(dir, (dir / "plain" / "sub").string(), log), 2) << log;  // its parent is a file
  EXPECT_NE(log.find("cannot create output directory"), std::string::npos) << log;
  EXPECT_EQ(enskog::testing::read_text((dir / "plain").string()), "x\n");
}

}  // namespace
