// The checkpoint file format: values come back in order, and a damaged, truncated or
// foreign file is refused with a message that says which.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "../test_support.hpp"
#include "enskog/core/error.hpp"
#include "enskog/core/rng.hpp"
#include "enskog/serial/checkpoint.hpp"

namespace {

namespace fs = std::filesystem;
using enskog::CheckpointReader;
using enskog::CheckpointWriter;

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
void write_bytes(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

std::string error_of(const fs::path& p) {
  try {
    (void)enskog::read_checkpoint(p);
  } catch (const enskog::Error& e) {
    return e.what();
  }
  return "";
}

fs::path sample_file() {
  const fs::path p = enskog::testing::scratch_root() / "enskog_ckpt_format.bin";
  CheckpointWriter out;
  out.tag("part");
  out.put(std::uint64_t{42});
  out.put(2.5);
  out.put(std::string("text"));
  out.put(std::vector<double>{1.0, 2.0, 3.0});
  enskog::Rng rng = enskog::make_rng(7, enskog::RngStream::driver);
  (void)rng();
  out.put(enskog::rng_state(rng));
  enskog::write_checkpoint(p, out);
  return p;
}

TEST(CheckpointFormat, ValuesComeBackInOrder) {
  const fs::path p = sample_file();
  CheckpointReader in = enskog::read_checkpoint(p);
  in.expect_tag("part");
  EXPECT_EQ(in.get<std::uint64_t>(), 42U);
  EXPECT_EQ(in.get<double>(), 2.5);
  EXPECT_EQ(in.get_string(), "text");
  std::vector<double> v;
  in.get(v);
  EXPECT_EQ(v, (std::vector<double>{1.0, 2.0, 3.0}));
  enskog::Rng original = enskog::make_rng(7, enskog::RngStream::driver);
  (void)original();
  enskog::Rng restored;
  ASSERT_TRUE(enskog::set_rng_state(restored, in.get_string()));
  EXPECT_EQ(restored(), original());
  EXPECT_TRUE(in.at_end());
  EXPECT_THROW((void)in.get<double>(), enskog::Error);  // nothing left
  fs::remove(p);
}

TEST(CheckpointFormat, RefusesDamagedTruncatedAndForeignFiles) {
  const fs::path p = sample_file();
  const std::string good = read_bytes(p);
  std::string flipped = good;
  flipped[flipped.size() - 5] ^= 0x10;
  write_bytes(p, flipped);
  EXPECT_NE(error_of(p).find("checksum mismatch"), std::string::npos) << error_of(p);
  write_bytes(p, good.substr(0, good.size() - 3));
  EXPECT_NE(error_of(p).find("corrupted"), std::string::npos) << error_of(p);
  write_bytes(p, "not a checkpoint at all, but long enough to have a header");
  EXPECT_NE(error_of(p).find("not an enskog checkpoint"), std::string::npos) << error_of(p);
  std::string other_version = good;
  other_version[8] = 99;
  write_bytes(p, other_version);
  EXPECT_NE(error_of(p).find("format version 99"), std::string::npos) << error_of(p);
  // A part read out of step says where.
  write_bytes(p, good);
  CheckpointReader in = enskog::read_checkpoint(p);
  try {
    in.expect_tag("other");
    FAIL() << "expected a refusal";
  } catch (const enskog::Error& e) {
    EXPECT_NE(std::string(e.what()).find("expected part 'other'"), std::string::npos) << e.what();
  }
  fs::remove(p);
}

}  // namespace
