// Bad input through the real executable, one row per case: a bad config, sweep file or
// command line must exit non-zero (and not with the internal-error status 3), name the
// key or argument at fault, and write nothing (the --out path does not exist after).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../test_support.hpp"

namespace {

namespace fs = std::filesystem;

struct BadInput {
  const char* name;         // the test's name
  const char* file;         // written to CASE/input.toml unless null; "{bytes}" writes non-UTF-8 bytes
  const char* args;         // the command line; {input} = CASE/input.toml, {dir} = CASE, {out} = CASE/out
  const char* expect;       // a substring of the output that names the key or argument
  bool unreadable = false;  // chmod 000 the input (skipped as root, who reads it anyway)
};

constexpr const char* run_input = "run {input} --out {out} --quiet";
constexpr const char* sweep_input = "sweep {input} --out {out} --quiet";

// clang-format off
const std::vector<BadInput> cases = {
    // Wrong types.
    {"PhiIsAString", "[system]\nphi = \"dense\"\n", run_input, "system.phi"},
    {"NParticlesIsAString", "[system]\nn_particles = \"many\"\n", run_input, "system.n_particles"},
    {"NParticlesIsFractional", "[system]\nn_particles = 100.5\n", run_input, "system.n_particles"},
    {"ClampTensileIsANumber", "[contact]\nclamp_tensile = 1\n", run_input, "contact.clamp_tensile"},
    {"HistogramTimesHoldAString", "[measure]\nhistogram_times = [0.1, \"x\"]\n", run_input, "measure.histogram_times"},
    {"SectionIsAValue", "system = 3\n", run_input, "'system'"},
    // Zero, negative, NaN.
    {"PhiZero", "[system]\nphi = 0.0\n", run_input, "system.phi"},
    {"PhiNegative", "[system]\nphi = -0.1\n", run_input, "system.phi"},
    {"PhiNaN", "[system]\nphi = nan\n", run_input, "system.phi"},
    {"RestitutionZero", "[contact]\nrestitution = 0.0\n", run_input, "contact.restitution"},
    {"RestitutionNaN", "[contact]\nrestitution = nan\n", run_input, "contact.restitution"},
    {"StiffnessNegative", "[contact]\nstiffness = -7e4\n", run_input, "contact.stiffness"},
    {"DtZero", "[run]\ndt = 0.0\n", run_input, "run.dt"},
    {"StepsZero", "[run]\nsteps = 0\n", run_input, "run.steps"},
    {"TemperatureNegative", "[drive]\ntemperature = -1.0\n", run_input, "drive.temperature"},
    {"TemperatureInfinite", "[drive]\ntemperature = inf\n", run_input, "drive.temperature"},
    {"SeedNegative", "[run]\nseed = -1\n", run_input, "run.seed"},
    {"ThreadsZero", "[run]\nthreads = 0\n", run_input, "run.threads"},
    {"HardTimeNegative", "[system]\nmodel = \"hard\"\n[run]\ntime = -5.0\n", run_input, "run.time"},
    // Out of range.
    {"PhiAbovePackingLimit", "[system]\nphi = 0.8\n", run_input, "system.phi"},
    {"PhiAboveRandomPackingLimit", "[system]\nphi = 0.65\ninit = \"random\"\n", run_input, "system.phi"},
    {"RestitutionAboveOne", "[contact]\nrestitution = 1.5\n", run_input, "contact.restitution"},
    {"NotAnFccCount", "[system]\nn_particles = 100\n", run_input, "system.n_particles"},
    {"UnknownHamakerConvention", "[contact]\nhamaker = 3e-10\nhamaker_convention = \"hamaker1937\"\n", run_input,
     "contact.hamaker_convention"},
    {"ShearRateNegative", "[shear]\nrate = -0.05\n", run_input, "shear.rate"},
    {"HardShearJumpBeyondThermalSpeeds", "[system]\nmodel = \"hard\"\n[shear]\nrate = 0.5\n", run_input,
     "shear.rate"},
    {"ShearJumpBeyondThermalSpeeds", "[shear]\nrate = 0.5\n", run_input, "shear.rate"},
    {"ShearWithGreenKubo", "[shear]\nrate = 0.05\n[measure]\nviscosity_green_kubo = true\n", run_input,
     "measure.viscosity_green_kubo"},
    {"ShearWithRdf", "[shear]\nrate = 0.05\n[measure]\nrdf_every = 10\n", run_input, "measure.rdf_every"},
    {"GreenKuboTimeNegative", "[measure]\nviscosity_green_kubo = true\ngreen_kubo_time = -1.0\n", run_input,
     "measure.green_kubo_time"},
    {"GreenKuboTimeWithoutGreenKubo", "[measure]\ngreen_kubo_time = 1.0\n", run_input, "measure.green_kubo_time"},
    {"GreenKuboTimeBeyondTheRun", "[run]\nsteps = 1000\n[measure]\nviscosity_green_kubo = true\ngreen_kubo_time = 1.0\n",
     run_input, "measure.green_kubo_time"},
    {"NTooLargeForMemory", "[system]\nn_particles = 4e12\n", run_input, "system.n_particles"},
    {"NTooLargeAsInteger", "[system]\nn_particles = 9223372036854775807\n", run_input, "system.n_particles"},
    // Unknown keys, sections and names.
    {"UnknownKey", "[system]\nphii = 0.3\n", run_input, "system.phii"},
    {"UnknownSection", "[sytem]\nphi = 0.3\n", run_input, "[sytem]"},
    {"UnknownDriver", "[drive]\nkind = \"shaker\"\n", run_input, "drive.kind"},
    {"UnknownInit", "[system]\ninit = \"bcc\"\n", run_input, "system.init"},
    {"UnknownModel", "[system]\nmodel = \"lennard_jones\"\n", run_input, "system.model"},
    // Contradictory keys.
    {"StepsWithTime", "[run]\nsteps = 1000\ntime = 0.1\n", run_input, "run.time"},
    {"HardOnlyKeyWithSoftModel", "[contact]\nelastic_below = 0.1\n", run_input, "contact.elastic_below"},
    {"SoftOnlyKeyWithHardModel", "[system]\nmodel = \"hard\"\n[run]\ndt = 1e-4\n", run_input, "run.dt"},
    {"AmplitudeWithRescale", "[drive]\nkind = \"rescale\"\namplitude = 1.0\n", run_input, "drive.amplitude"},
    {"TunedDriveOnElasticSpheres", "[drive]\nkind = \"random_acceleration\"\n", run_input, "drive.kind"},
    // Files.
    {"TomlSyntaxError", "[system\nphi = 0.3\n", run_input, "input.toml"},
    {"NotText", "{bytes}", run_input, "input.toml"},
    {"MissingConfigFile", nullptr, run_input, "does not exist"},
    {"ConfigIsADirectory", nullptr, "run {dir} --out {out}", "is a directory"},
    {"UnreadableConfig", "[system]\nphi = 0.3\n", run_input, "input.toml", true},
    // Command lines of enskog run.
    {"SetWithoutSection", "", "run {input} --out {out} --set phi=0.3", "--set"},
    {"SetWithoutValue", "", "run {input} --out {out} --set system.phi", "--set"},
    {"SetEmptySection", "", "run {input} --out {out} --set .phi=0.3", "--set"},
    {"SetWrongType", "", "run {input} --out {out} --set system.phi=dense", "system.phi"},
    {"SetUnknownKey", "", "run {input} --out {out} --set run.stepz=10", "run.stepz"},
    {"RunWithoutConfig", nullptr, "run --out {out}", "config file"},
    {"RunUnknownOption", "", "run {input} --out {out} --steps 10", "--steps"},
    {"ResumeWithoutCheckpoint", nullptr, "run --resume {out}", "checkpoint"},
    {"ResumeWithForce", nullptr, "run --resume {out} --force", "--force"},
    {"UnknownCommand", nullptr, "simulate {input} --out {out}", "simulate"},
    // Sweep files and command lines.
    {"SweepFileMissing", nullptr, sweep_input, "does not exist"},
    {"SweepFileIsADirectory", nullptr, "sweep {dir} --out {out}", "is a directory"},
    {"SweepUnknownSection", "[sweeps]\nname = \"x\"\n", sweep_input, "[sweeps]"},
    {"SweepUnknownKey", "[sweep]\nnmae = \"x\"\n", sweep_input, "sweep.nmae"},
    {"SweepEmptyList", "[vary]\nphi = []\n", sweep_input, "phi"},
    {"SweepUnknownParameter", "[vary]\nporosity = [0.1]\n", sweep_input, "porosity"},
    {"SweepBadPoint", "[vary]\nphi = [0.1, 0.9]\n", sweep_input, "system.phi"},
    {"SweepParallelNegative", "[sweep]\nparallel = -1\n", sweep_input, "sweep.parallel"},
    {"SweepMissingBase", "[sweep]\nbase = \"missing.toml\"\n", sweep_input, "sweep.base"},
    {"SweepDuplicatePoint", "[vary]\nphi = [0.1, 0.1]\n", sweep_input, "appears twice"},
    {"SweepTooManyPoints",
     "[vary]\nseed = [1,2,3,4,5,6,7,8,9,10]\nT = [1,2,3,4,5,6,7,8,9,10]\nphi = [0.1,0.2,0.3,0.4,0.5]\n"
     "e = [0.5,0.6,0.7,0.8,0.9]\nsteps = [1000,2000,3000,4000,5000]\n",
     sweep_input, "sweep [vary]"},
    {"SweepCliParallelNegative", "[vary]\nphi = [0.1]\n", "sweep {input} --out {out} --parallel -3", "--parallel"},
    // enskog theory and reproduce.
    {"TheoryUnknownQuantity", nullptr, "theory pressure --out {out}", "quantity"},
    {"TheoryUnknownClosure", nullptr, "theory g0 --closure nope --out {out}", "closure"},
    {"TheoryPhiRangeBackwards", nullptr, "theory g0 --phi 0.6:0.1:0.1 --out {out}", "--phi"},
    {"TheoryPhiNotANumber", nullptr, "theory g0 --phi dense --out {out}", "--phi"},
    {"TheoryRestitutionAboveOne", nullptr, "theory y --e 1.5 --out {out}", "--e"},
    {"TheoryTemperatureNegative", nullptr, "theory viscosity --temperature -1 --out {out}", "--temperature"},
    {"TheoryMassNaN", nullptr, "theory conductivity --mass nan --out {out}", "--mass"},
    {"ReproduceUnknownStudy", nullptr, "reproduce nature2020 --out {out} --quiet", "study"},
    {"ReproduceSeedZero", nullptr, "reproduce ye2005 --seed 0 --out {out} --quiet", "--seed"},
    // The allowed sections are all listed, [shear] among them.
    {"UnknownSectionListsEveryAllowedOne", "[sytem]\nphi = 0.3\n", run_input, "[shear]"},
    // JSON files of the wrong shape (read by export closure and units --summary).
    {"ClosureRecommendedIsAString", "{\"closures\": [{\"recommended\": \"yes\"}]}",
     "export closure {input} --format c --out {out}", "closure.recommended"},
    {"ClosureNameIsANumber", "{\"closures\": [{\"recommended\": true, \"name\": 3}]}",
     "export closure {input} --format c --out {out}", "closure.name"},
    {"ClosureValidityPhiHoldsAString",
     "{\"closures\": [{\"recommended\": true, \"name\": \"contacts_times_phi_polynomial\", \"coefficients\": [1.0], "
     "\"bound_pair_fraction\": 0.1, \"material\": {\"diameter\": 5e-5, \"density\": 1500, \"cohesion_range\": 1e-9, "
     "\"length_factor\": 1}, \"validity\": {\"phi\": [\"low\", 0.5]}}]}",
     "export closure {input} --format c --out {out}", "closure.validity.phi"},
    {"UnitsSummaryMeanIsAString", "{\"T\": {\"mean\": \"hot\"}}",
     "units --diameter 5e-5 --density 1500 --granular-temperature 1e-5 --max-overlap 0.005 --summary {input} --out {out}",
     "T.mean"},
};
// clang-format on

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

// For gtest's messages: the case's name, not its bytes.
void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, ExitsNonZeroNamingTheCauseAndWritesNothing) {
  const BadInput& c = GetParam();
  if (c.unreadable && ::geteuid() == 0) GTEST_SKIP() << "root reads a file of mode 000";
  const fs::path dir = enskog::testing::scratch_root() / "enskog_bad_input" / c.name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path input = dir / "input.toml";
  const fs::path out = dir / "out";
  if (c.file != nullptr) {
    std::ofstream f(input, std::ios::binary);
    if (std::string(c.file) == "{bytes}") {
      f << std::string("\xff\xfe\x00\x01[system]\x80", 12);
    } else {
      f << c.file;
    }
  }
  if (c.unreadable) ::chmod(input.c_str(), 0);
  std::string args = replace_all(c.args, "{input}", input.string());
  args = replace_all(args, "{dir}", dir.string());
  args = replace_all(args, "{out}", out.string());
  const fs::path log = dir / "log.txt";
  const int status = std::system((std::string(ENSKOG_BINARY) + " " + args + " > " + log.string() + " 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  ASSERT_TRUE(WIFEXITED(status)) << args;
  EXPECT_NE(WEXITSTATUS(status), 0) << args << "\n" << text.str();
  EXPECT_NE(WEXITSTATUS(status), 3) << "an internal error, not a message about the input: " << text.str();
  EXPECT_EQ(text.str().find("internal error"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find(c.expect), std::string::npos) << args << "\nexpected '" << c.expect << "' in:\n"
                                                          << text.str();
  EXPECT_FALSE(fs::exists(out)) << args << " wrote " << out;
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Cli, BadInputTest, ::testing::ValuesIn(cases),
                         [](const ::testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

TEST(BadInput, TheTableHasAtLeastThirtyCases) { EXPECT_GE(cases.size(), 30U); }

}  // namespace

namespace {

// An N under the index limit but beyond this machine's memory is refused before anything
// is allocated or written (skipped on machines with more than 256 B x 1.3e8 = 34 GB).
TEST(BadInputMemory, NBeyondThisMachinesMemoryIsRefusedBeforeAllocating) {
  const double memory = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGE_SIZE));
  const double n = std::ceil(1.01 * memory / 256.0);
  if (!(n < 1.3e8)) GTEST_SKIP() << "this machine has more memory than any allowed N needs";
  const fs::path dir = enskog::testing::scratch_root() / "enskog_bad_input_memory";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "input.toml") << "[system]\ninit = \"random\"\nn_particles = " << static_cast<long long>(n)
                                    << "\n";
  std::string log;
  const int status = enskog::testing::run_enskog(
      "run " + (dir / "input.toml").string() + " --quiet --out " + (dir / "out").string(), dir / "log.txt", &log);
  EXPECT_EQ(status, 2) << log;
  EXPECT_NE(log.find("system.n_particles"), std::string::npos) << log;
  EXPECT_NE(log.find("GB of memory"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
