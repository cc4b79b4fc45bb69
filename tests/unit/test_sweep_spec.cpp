// Sweep files: the product of [vary] lists and the [[point]] blocks become validated
// points with stable names; bad sweeps fail before anything runs, naming what is wrong.
#include <gtest/gtest.h>

#include <string>

#include "enskog/core/error.hpp"
#include "enskog/sweep/sweep_runner.hpp"
#include "enskog/sweep/sweep_spec.hpp"

namespace {

using enskog::Error;
using enskog::parse_sweep;

toml::table parse(const std::string& text) { return toml::parse(text); }

std::string error_of(const std::string& text) {
  try {
    parse_sweep(parse(text));
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(SweepSpec, ProductOfListsThenExplicitPoints) {
  const auto spec = parse_sweep(parse(R"(
[sweep]
name = "demo"
[base.system]
n_particles = 108
[vary]
phi = [0.1, 0.3]
e = [1.0, 0.9, 0.8]
[[point]]
phi = 0.45
driver = "random_acceleration"
e = 0.9
)"));
  EXPECT_EQ(spec.name, "demo");
  ASSERT_EQ(spec.points.size(), 7U);
  for (const auto& p : spec.points) EXPECT_EQ(p.config.system.n_particles, 108);
  // [vary] keys in alphabetical order: e outermost.
  EXPECT_EQ(spec.points[0].name, "e=1.0_phi=0.1");
  EXPECT_EQ(spec.points[1].name, "e=1.0_phi=0.3");
  EXPECT_DOUBLE_EQ(spec.points[5].config.contact.restitution, 0.8);
  EXPECT_DOUBLE_EQ(spec.points[5].config.system.phi, 0.3);
  EXPECT_EQ(spec.points[6].name, "driver=random-acceleration_e=0.9_phi=0.45");
  EXPECT_EQ(spec.points[6].config.drive.kind, "random_acceleration");
  EXPECT_EQ(spec.points[6].config.system.n_particles, 108);  // the base value
  EXPECT_EQ(spec.varied_keys, (std::vector<std::string>{"contact.restitution", "system.phi", "drive.kind"}));
}

TEST(SweepSpec, AliasesAndDottedKeysMeanTheSameKey) {
  EXPECT_EQ(enskog::sweep_key("K"), "contact.stiffness");
  EXPECT_EQ(enskog::sweep_key("A"), "contact.hamaker");
  EXPECT_EQ(enskog::sweep_key("T"), "drive.temperature");
  EXPECT_EQ(enskog::sweep_key("run.skin"), "run.skin");
  const auto a = parse_sweep(parse("[vary]\nK = [700.0]\n"));
  const auto b = parse_sweep(parse("[vary]\n\"contact.stiffness\" = [700.0]\n"));
  EXPECT_DOUBLE_EQ(a.points[0].config.contact.stiffness, 700.0);
  EXPECT_DOUBLE_EQ(b.points[0].config.contact.stiffness, 700.0);
}

TEST(SweepSpec, NoVariationIsOnePointNamedBase) {
  const auto spec = parse_sweep(parse("[base.system]\nphi = 0.2\n"));
  ASSERT_EQ(spec.points.size(), 1U);
  EXPECT_EQ(spec.points[0].name, "base");
  EXPECT_DOUBLE_EQ(spec.points[0].config.system.phi, 0.2);
}

TEST(SweepSpec, BadSweepsNameWhatIsWrong) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"[vary]\nphi = [0.1, 0.9]\n", "system.phi"},               // a point out of range
      {"[vary]\nfoo = [1]\n", "foo"},                             // not a parameter
      {"[vary]\nphi = []\n", "phi"},                              // empty list
      {"[vary]\nphi = 0.3\n", "phi"},                             // not a list
      {"[sweep]\nparallel = -1\n", "sweep.parallel"},             // negative
      {"[sweep]\nspeed = 2\n", "sweep.speed"},                    // unknown key
      {"[sweep]\nbase = \"no_such_file.toml\"\n", "sweep.base"},  // missing base
      {"[other]\nx = 1\n", "[other]"},                            // unknown section
      {"[[point]]\nphi = 0.3\n[[point]]\nphi = 0.3\n", "twice"},  // duplicate point
      {"[[point]]\nphi = [0.3]\n", "phi"},                        // a list as a point value
      {"[base.system]\nphi = \"x\"\n", "system.phi"},             // wrong type in the base
      {"[vary]\nmodel = [\"hard\"]\n[base.contact]\nstiffness = 7e4\n", "contact.stiffness"},  // key of the other model
  };
  for (const auto& [text, expected] : cases) {
    const std::string message = error_of(text);
    EXPECT_NE(message.find(expected), std::string::npos) << text << " -> '" << message << "'";
  }
}

TEST(SweepSpec, ResultsTableHasOneRowPerFinishedPoint) {
  const auto spec = parse_sweep(parse("[vary]\nphi = [0.1, 0.2, 0.3]\n"));
  std::vector<enskog::PointOutcome> outcomes(3);
  for (std::size_t i = 0; i < 3; ++i) outcomes[i].point = &spec.points[i];
  outcomes[0].status = enskog::PointOutcome::Status::finished;
  outcomes[0].summary = {{"y", {{"mean", 0.5}, {"stderr", 0.01}}}, {"T", {{"mean", 1.0}, {"stderr", 0.0}}}};
  outcomes[2].status = enskog::PointOutcome::Status::failed;
  outcomes[2].error = "key 'x', \"quoted\"";
  const std::string csv = enskog::results_table(spec, outcomes);
  std::vector<std::string> lines;
  std::stringstream s(csv);
  for (std::string l; std::getline(s, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 3U);  // header, the finished point, the failed one; not the pending one
  EXPECT_EQ(lines[0].rfind("point,status,model,N,phi,", 0), 0U);
  EXPECT_EQ(lines[1].rfind("phi=0.1,ok,soft,500,0.1,", 0), 0U) << lines[1];
  EXPECT_NE(lines[1].find(",0.5,0.01,"), std::string::npos) << lines[1];
  EXPECT_EQ(lines[2].rfind("phi=0.3,failed,", 0), 0U) << lines[2];
  EXPECT_NE(lines[2].find("\"key 'x', \"\"quoted\"\"\""), std::string::npos) << lines[2];
}

}  // namespace
