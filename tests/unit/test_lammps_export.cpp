// `enskog export lammps` without LAMMPS: the files written, the numbers in them
// (recomputed here from docs/theory.md, not taken from the exporter), the start state
// against the first snapshot of `enskog run`, and the refusal of what has no LAMMPS
// equivalent. The runs against LAMMPS itself are in tests/validation/lammps/.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "../test_support.hpp"
#include "enskog/app/run_simulation.hpp"
#include "enskog/config/run_config.hpp"
#include "enskog/contact/hamaker.hpp"
#include "enskog/core/error.hpp"
#include "enskog/export/lammps_export.hpp"
#include "enskog/serial/snapshot_files.hpp"

namespace {

namespace fs = std::filesystem;
using enskog::testing::read_text;

int run(const std::string& args, std::string* output = nullptr) { return enskog::testing::run_enskog(args, output); }

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = enskog::testing::scratch_root() / name;
  fs::remove_all(dir);
  return dir;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string l; std::getline(s, l);) out.push_back(l);
  return out;
}

std::vector<std::string> words(const std::string& line) {
  std::stringstream s(line);
  std::vector<std::string> out;
  for (std::string w; s >> w;) out.push_back(w);
  return out;
}

// The words of the first deck line whose first word is `command` (and second `second`, if given).
std::vector<std::string> command(const std::string& deck, const std::string& first, const std::string& second = "") {
  for (const auto& l : lines_of(deck)) {
    const auto w = words(l);
    if (!w.empty() && w[0] == first && (second.empty() || (w.size() > 1 && w[1] == second))) return w;
  }
  return {};
}

// A LAMMPS data file of atom_style sphere: per atom id -> the numbers of its Atoms and
// Velocities lines, and the header counts and box.
struct DataFile {
  long atoms = -1;
  double xlo = NAN, xhi = NAN;
  std::map<long, std::vector<double>> atom, velocity;
};

DataFile read_data(const std::string& text) {
  DataFile d;
  std::map<long, std::vector<double>>* section = nullptr;
  for (const auto& l : lines_of(text)) {
    const auto w = words(l);
    if (w.empty()) continue;
    if (w.size() == 2 && w[1] == "atoms") d.atoms = std::stol(w[0]);
    if (w.size() == 4 && w[2] == "xlo") {
      d.xlo = std::stod(w[0]);
      d.xhi = std::stod(w[1]);
    }
    if (w[0] == "Atoms") section = &d.atom;
    if (w[0] == "Velocities") section = &d.velocity;
    if (section != nullptr && std::isdigit(static_cast<unsigned char>(w[0][0])) != 0) {
      std::vector<double> v;
      for (std::size_t k = 1; k < w.size(); ++k) v.push_back(std::stod(w[k]));
      (*section)[std::stol(w[0])] = v;
    }
  }
  return d;
}

const double pi = std::numbers::pi;
const double mass = 4.0 / 3.0 * pi;  // radius 1, density 1 (docs/theory.md, Table 1)

enskog::RunConfig config_with(const std::vector<std::string>& overrides) {
  return enskog::parse_run_config(toml::table{}, overrides);
}

TEST(LammpsExport, DeckHoldsTheMappedNumbers) {
  const auto config =
      config_with({"system.phi=0.3", "contact.restitution=0.9", "contact.stiffness=70000", "run.dt=1e-4",
                   "run.equilibration_steps=1000", "run.steps=5000", "run.sample_every=50", "run.skin=0.12"});
  const auto input = enskog::make_lammps_input(config, enskog::initial_system(config), "test");
  const std::string& deck = input.deck;
  // gamma_n = eta / m_eff, eta from e (docs/theory.md, eq 15), m_eff = m/2.
  const double meff = mass / 2.0, le = std::log(0.9);
  const double eta = 2.0 * std::sqrt(meff * 70000.0) * (-le) / std::sqrt(pi * pi + le * le);
  const auto pair = command(deck, "pair_style");
  ASSERT_EQ(pair.size(), 8U) << deck;
  EXPECT_EQ(pair[1], "gran/hooke");
  EXPECT_DOUBLE_EQ(std::stod(pair[2]), 70000.0);  // kn = K
  EXPECT_DOUBLE_EQ(std::stod(pair[3]), 0.0);      // kt
  EXPECT_NEAR(std::stod(pair[4]), eta / meff, 1e-12 * eta / meff);
  EXPECT_DOUBLE_EQ(std::stod(pair[5]), 0.0);  // gamma_t
  EXPECT_DOUBLE_EQ(std::stod(pair[6]), 0.0);  // xmu
  EXPECT_EQ(pair[7], "0");                    // dampflag
  EXPECT_DOUBLE_EQ(std::stod(command(deck, "timestep").at(1)), 1e-4);
  EXPECT_DOUBLE_EQ(std::stod(command(deck, "neighbor").at(1)), 0.12);
  // Rescaling to T = 1 every step, window 0, fraction 1, on a 3N-degree-of-freedom T.
  const auto rescale = command(deck, "fix", "rescale");
  ASSERT_EQ(rescale.size(), 9U) << deck;  // fix ID group temp/rescale N Tstart Tstop window fraction
  EXPECT_EQ(rescale[3], "temp/rescale");
  EXPECT_EQ(rescale[4], "1");
  EXPECT_DOUBLE_EQ(std::stod(rescale[5]), 1.0);
  EXPECT_DOUBLE_EQ(std::stod(rescale[6]), 1.0);
  EXPECT_DOUBLE_EQ(std::stod(rescale[7]), 0.0);
  EXPECT_DOUBLE_EQ(std::stod(rescale[8]), 1.0);
  EXPECT_NE(deck.find("compute_modify t_rescale extra/dof 0"), std::string::npos);
  EXPECT_NE(deck.find("compute_modify t_sample extra/dof 0"), std::string::npos);
  EXPECT_NE(deck.find("fix_modify     rescale temp t_rescale"), std::string::npos);
  // One run of equilibration + measured steps, samples every 50 steps from step 1001 on.
  EXPECT_EQ(command(deck, "run").at(1), "6000");
  const auto samples = command(deck, "fix", "samples");
  ASSERT_GE(samples.size(), 8U);
  EXPECT_EQ(samples[3], "ave/time");
  EXPECT_EQ(samples[4], "50");
  EXPECT_EQ(samples[5], "1");
  EXPECT_EQ(samples[6], "50");
  const auto start = std::find(samples.begin(), samples.end(), "start");
  ASSERT_NE(start, samples.end());
  EXPECT_EQ(*(start + 1), "1001");
  EXPECT_EQ(input.mapping.samples, 100);
  EXPECT_NE(deck.find("variable       y equal c_p_virial*vol/(atoms*c_t_sample)"), std::string::npos);
  EXPECT_NE(deck.find("compute        p_virial all pressure NULL virial"), std::string::npos);
  EXPECT_EQ(deck.find("hybrid/overlay"), std::string::npos) << "no vdW table without cohesion";
  EXPECT_EQ(deck.find(enskog::lammps_table_file), std::string::npos);
  EXPECT_TRUE(input.table.empty());
}

// Runs in the deck: their step counts, and the step the sampling fixes are defined at.
std::vector<long> runs_of(const std::string& deck, long* sampling_defined_after = nullptr) {
  std::vector<long> runs;
  for (const auto& l : lines_of(deck)) {
    const auto w = words(l);
    if (w.size() == 2 && w[0] == "run") runs.push_back(std::stol(w[1]));
    if (w.size() > 1 && w[0] == "fix" && w[1] == "samples" && sampling_defined_after != nullptr) {
      long sum = 0;
      for (const long r : runs) sum += r;
      *sampling_defined_after = sum;
    }
  }
  return runs;
}

TEST(LammpsExport, SamplingStartsAfterEquilibrationForAnyLength) {
  // LAMMPS's fix ave/time (Nrepeat 1) also samples the step it is defined on if that is a
  // multiple of the interval; the deck must never sample a step <= equilibration_steps.
  struct Expect {
    long neq, every, defined_after;
  };
  for (const Expect x : {Expect{0, 50, 1}, Expect{30, 50, 30}, Expect{50, 50, 0}, Expect{1000, 50, 0},
                         Expect{1025, 50, 0}, Expect{0, 1, 1}}) {
    const auto config = config_with({"run.equilibration_steps=" + std::to_string(x.neq), "run.steps=500",
                                     "run.sample_every=" + std::to_string(x.every)});
    const auto input = enskog::make_lammps_input(config, enskog::initial_system(config), "test");
    long defined_after = -1;
    const auto runs = runs_of(input.deck, &defined_after);
    long total = 0;
    for (const long r : runs) total += r;
    EXPECT_EQ(total, x.neq + 500) << x.neq << " " << x.every;
    EXPECT_EQ(defined_after, x.defined_after) << x.neq << " " << x.every;
    // Defined on a step that is no multiple of the interval, or early enough that
    // `start` excludes the step itself.
    EXPECT_TRUE(defined_after % x.every != 0 || defined_after + x.every < x.neq + 1 || x.every == 1)
        << x.neq << " " << x.every;
    EXPECT_EQ(input.mapping.samples, (x.neq + 500) / x.every - x.neq / x.every);
  }
}

TEST(LammpsExport, ClampTensileIsLimitDampingAndNoDriveHasNoThermostat) {
  const auto config = config_with({"contact.clamp_tensile=true", "drive.kind=\"none\"", "contact.restitution=0.8"});
  const auto input = enskog::make_lammps_input(config, enskog::initial_system(config), "test");
  const auto pair = command(input.deck, "pair_style");
  ASSERT_EQ(pair.size(), 9U) << input.deck;
  EXPECT_EQ(pair[8], "limit_damping");
  EXPECT_TRUE(command(input.deck, "fix", "rescale").empty());
  EXPECT_EQ(input.deck.find("temp/rescale"), std::string::npos);
}

// Shear: a triclinic box deformed at xy erate G with remap v, T and the thermostat on
// temp/deform, P_xy sampled, and the start's x velocities moved by G L / 2 into
// LAMMPS's streaming frame (G y instead of G (y - L/2)).
TEST(LammpsExport, ShearIsFixDeformOnATriclinicBoxInLammpsStreamingFrame) {
  const auto config = config_with({"shear.rate=0.05", "measure.rdf_every=0"});
  const auto start = enskog::initial_system(config);
  const auto input = enskog::make_lammps_input(config, start, "test");
  const auto deform = command(input.deck, "fix", "shear");
  ASSERT_EQ(deform.size(), 12U) << input.deck;  // ... remap v flip yes
  EXPECT_EQ(deform[3], "deform");
  EXPECT_EQ(deform[5], "xy");
  EXPECT_EQ(deform[6], "erate");
  EXPECT_DOUBLE_EQ(std::stod(deform[7]), 0.05);
  EXPECT_EQ(deform[8], "remap");
  EXPECT_EQ(deform[9], "v");
  EXPECT_NE(input.deck.find("compute        t_sample all temp/deform"), std::string::npos);
  EXPECT_NE(input.deck.find("compute        t_rescale all temp/deform"), std::string::npos);
  EXPECT_NE(input.deck.find(enskog::lammps_shear_stress_file), std::string::npos);
  EXPECT_NE(input.data.find("0 0 0 xy xz yz"), std::string::npos);
  const DataFile data = read_data(input.data);
  const double shift = 0.5 * 0.05 * input.mapping.box_length;
  for (std::size_t i = 0; i < start.size(); ++i) {
    const auto& v = data.velocity.at(static_cast<long>(start.particles.id[i]) + 1);
    EXPECT_DOUBLE_EQ(v[0], start.particles.vx[i] + shift);
    EXPECT_EQ(v[1], start.particles.vy[i]);
  }
  // Unsheared decks keep the plain box and temperature.
  const auto plain = enskog::make_lammps_input(config_with({}), enskog::initial_system(config_with({})), "test");
  EXPECT_EQ(plain.deck.find("deform"), std::string::npos);
  EXPECT_EQ(plain.data.find("xy xz yz"), std::string::npos);
}

TEST(LammpsExport, DataFileIsTheStartOfEnskogRun) {
  // The export through the executable, and `enskog run` of the same config with a
  // snapshot at t = 0: the data file must hold that snapshot's positions and
  // velocities (17 digits read back to the same doubles), in id order.
  const fs::path out = fresh_dir("enskog_export_data");
  const fs::path runs = fresh_dir("enskog_export_run");
  const std::string config = std::string(ENSKOG_SOURCE_DIR) + "/examples/quick_elastic.toml";
  const std::string set =
      " --set system.n_particles=256 --set system.phi=0.35 --set system.init=\\\"soft_compression\\\""
      " --set run.seed=7 --set run.equilibration_steps=0 --set run.steps=10 --set run.sample_every=10"
      " --set measure.snapshot_interval=1 --set measure.snapshot_final=false --set measure.histogram_times=[] --set "
      "measure.rdf_every=0";
  std::string text;
  ASSERT_EQ(run("export lammps " + config + set + " --out " + out.string(), &text), 0) << text;
  ASSERT_EQ(run("run " + config + set + " --quiet --out " + runs.string(), &text), 0) << text;
  for (const char* f : {enskog::lammps_deck_file, enskog::lammps_data_file}) EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_FALSE(fs::exists(out / enskog::lammps_table_file));
  const DataFile data = read_data(read_text((out / enskog::lammps_data_file).string()));
  // The only snapshot (interval 1 > the run's 0.001, no final one) is that of t = 0.
  const auto first = enskog::read_last_xyz_frame(runs / "snapshots.xyz");
  ASSERT_TRUE(first.time.has_value());
  ASSERT_NEAR(*first.time, 0.0, 1e-12);
  EXPECT_EQ(data.atoms, 256);
  ASSERT_EQ(data.atom.size(), 256U);
  ASSERT_EQ(data.velocity.size(), 256U);
  // L from phi: N (pi/6) d^3 = phi L^3 with d = 2.
  const double length = std::cbrt(256.0 * pi / 6.0 * 8.0 / 0.35);
  EXPECT_DOUBLE_EQ(data.xlo, 0.0);
  EXPECT_NEAR(data.xhi, length, 1e-12 * length);
  ASSERT_TRUE(first.velocities.has_value());
  for (long id = 1; id <= 256; ++id) {
    const auto& a = data.atom.at(id);  // type diameter density x y z
    const auto& v = data.velocity.at(id);
    ASSERT_EQ(a.size(), 6U);
    EXPECT_DOUBLE_EQ(a[1], 2.0);
    // LAMMPS's mass: pi/6 d^3 density must be m.
    EXPECT_NEAR(pi / 6.0 * 8.0 * a[2], mass, 1e-14 * mass);
    const auto& r = first.positions[static_cast<std::size_t>(id - 1)];
    const auto& u = (*first.velocities)[static_cast<std::size_t>(id - 1)];
    EXPECT_EQ(a[3], r.x) << id;
    EXPECT_EQ(a[4], r.y) << id;
    EXPECT_EQ(a[5], r.z) << id;
    EXPECT_EQ(v[0], u.x) << id;
    EXPECT_EQ(v[1], u.y) << id;
    EXPECT_EQ(v[2], u.z) << id;
    EXPECT_EQ(v[3], 0.0);  // no spin
  }
  EXPECT_NE(text.find("y  ="), std::string::npos);
  fs::remove_all(out);
  fs::remove_all(runs);
}

TEST(LammpsExport, VdwTableIsEnskogsHamakerLaw) {
  const double a = 3e-10, z0 = 8e-6, range = 0.2, max_overlap = 0.05;
  const auto config =
      config_with({"contact.hamaker=3e-10", "contact.z0=8e-6", "contact.cohesion_range=0.2", "run.max_overlap=0.05"});
  const auto input = enskog::make_lammps_input(config, enskog::initial_system(config), "test");
  ASSERT_FALSE(input.table.empty());
  const auto pair = command(input.deck, "pair_style");
  ASSERT_GE(pair.size(), 12U) << input.deck;
  EXPECT_EQ(pair[1], "hybrid/overlay");
  EXPECT_EQ(pair[2], "gran/hooke");
  EXPECT_EQ(pair[9], "table");
  EXPECT_EQ(pair[10], "linear");
  const long n = std::stol(pair[11]);
  const auto coeff = command(input.deck, "pair_coeff", "1");
  ASSERT_EQ(coeff.size(), 6U) << input.deck;
  EXPECT_EQ(coeff[3], "table");
  EXPECT_EQ(coeff[4], enskog::lammps_table_file);
  // The table: keyword, "N n RSQ lo hi", then n rows "i r U F".
  const auto table = lines_of(input.table);
  std::size_t k = 0;
  while (k < table.size() && (table[k].empty() || table[k][0] == '#')) ++k;
  ASSERT_LT(k + 2, table.size());
  EXPECT_EQ(table[k], coeff[5]);
  const auto header = words(table[k + 1]);
  ASSERT_EQ(header.size(), 5U);
  EXPECT_EQ(std::stol(header[1]), n);  // as many points as pair_style table's N: no splining
  EXPECT_EQ(header[2], "RSQ");
  const double d = 2.0, r_lo = d * (1.0 - max_overlap), r_hi = d + range;
  EXPECT_DOUBLE_EQ(std::stod(header[3]), r_lo);
  EXPECT_DOUBLE_EQ(std::stod(header[4]), r_hi);
  std::vector<std::vector<double>> rows;
  for (std::size_t i = k + 2; i < table.size(); ++i) {
    if (table[i].empty()) continue;
    std::vector<double> v;
    for (const auto& w : words(table[i])) v.push_back(std::stod(w));
    rows.push_back(v);
  }
  ASSERT_EQ(static_cast<long>(rows.size()), n);
  // eqs 16-17 and the integral of 17 (docs/theory.md), written out here.
  const auto force = [&](double r) { return -a * d / (12.0 * std::pow(std::max(r - d, z0), 2)); };
  const auto energy = [&](double r) {
    const double z = r - d;
    return z > z0 ? -a * d / (12.0 * z) : -a * d / (12.0 * z0) + a * d / (12.0 * z0 * z0) * (z - z0);
  };
  const enskog::HamakerCohesion law{a, d, z0, range};
  double widest = 0.0;
  bool saw_overlap = false, saw_saturated_gap = false, saw_tail = false;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& row = rows[i];
    ASSERT_EQ(row.size(), 4U);
    EXPECT_EQ(row[0], static_cast<double>(i + 1));
    // LAMMPS's RSQ grid, as pair_table.cpp computes it.
    const double r = std::sqrt(r_lo * r_lo + (r_hi * r_hi - r_lo * r_lo) * static_cast<double>(i) /
                                                 static_cast<double>(rows.size() - 1));
    ASSERT_NEAR(row[1], r, 1e-14 * r) << i;
    if (i > 0) widest = std::max(widest, row[1] - rows[i - 1][1]);
    // At the file's r (Z = r - d loses digits, so the same r on both sides).
    EXPECT_NEAR(row[3], force(row[1]), 1e-13 * std::abs(force(row[1]))) << "r = " << r;
    EXPECT_NEAR(row[2], energy(row[1]), 1e-13 * std::abs(energy(row[1]))) << "r = " << r;
    if (i + 1 < rows.size()) {
      EXPECT_DOUBLE_EQ(row[3], law.force(row[1] - d)) << "r = " << r;
    }
    saw_overlap = saw_overlap || r < d - 0.05;
    saw_saturated_gap = saw_saturated_gap || (r > d && r - d < z0);
    saw_tail = saw_tail || r - d > 10.0 * z0;
  }
  EXPECT_TRUE(saw_overlap && saw_saturated_gap && saw_tail);
  EXPECT_LE(widest, z0 * (1.0 + 1e-9));  // the kink at Z0 is resolved
  EXPECT_DOUBLE_EQ(rows.front()[1], r_lo);
  EXPECT_NEAR(rows.back()[1], r_hi, 1e-14);
  // The energy column integrates the force column (LAMMPS checks F = -dU/dr): the
  // secant slope between two points equals the mean force, away from the kink.
  for (std::size_t i = 1; i < rows.size(); i += 997) {
    const double z_lo = rows[i - 1][1] - d, z_hi = rows[i][1] - d;
    if (z_lo < z0 && z_hi > z0) continue;
    const double slope = -(rows[i][2] - rows[i - 1][2]) / (rows[i][1] - rows[i - 1][1]);
    const double mean = 0.5 * (rows[i][3] + rows[i - 1][3]);
    EXPECT_NEAR(slope, mean, 1e-3 * std::abs(mean) + 1e-12) << "r = " << rows[i][1];
  }
}

TEST(LammpsExport, UnexportableConfigsAreRefusedNamingTheKey) {
  const auto refused = [](const std::vector<std::string>& overrides, const std::string& key) {
    const auto config = config_with(overrides);
    try {
      enskog::require_lammps_exportable(config);
      ADD_FAILURE() << key << " accepted";
    } catch (const enskog::Error& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_NE(std::string(e.what()).find("LAMMPS"), std::string::npos) << e.what();
    }
  };
  refused({"system.model=\"hard\""}, "system.model");
  refused({"drive.kind=\"random_acceleration\"", "contact.restitution=0.9"}, "drive.kind");
  refused({"contact.hamaker=3e-10", "contact.z0=1e-8"}, "contact.z0");
  EXPECT_NO_THROW(enskog::require_lammps_exportable(config_with({"contact.hamaker=3e-10"})));

  // Through the executable: exit status 2, the key and the allowed values named, nothing written.
  const fs::path out = fresh_dir("enskog_export_refused");
  const std::string config = std::string(ENSKOG_SOURCE_DIR) + "/examples/quick_elastic.toml";
  std::string text;
  EXPECT_EQ(run("export lammps " + config +
                    " --set drive.kind=\\\"random_acceleration\\\" --set "
                    "contact.restitution=0.9 --out " +
                    out.string(),
                &text),
            2);
  EXPECT_NE(text.find("drive.kind"), std::string::npos) << text;
  EXPECT_NE(text.find("\"rescale\""), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run("export lammps " + std::string(ENSKOG_SOURCE_DIR) + "/examples/hard_spheres.toml --out " + out.string(),
                &text),
            2);
  EXPECT_NE(text.find("system.model"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_NE(run("export gromacs " + config + " --out " + out.string(), &text), 0);
  EXPECT_FALSE(fs::exists(out));
  // A non-empty output directory is refused without --force, and left as it was.
  fs::create_directories(out);
  std::ofstream(out / "keep.txt") << "x";
  EXPECT_EQ(run("export lammps " + config + " --out " + out.string(), &text), 2);
  EXPECT_NE(text.find("--force"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(out / enskog::lammps_deck_file));
  EXPECT_EQ(run("export lammps " + config + " --out " + out.string() + " --force", &text), 0) << text;
  EXPECT_TRUE(fs::exists(out / enskog::lammps_deck_file));
  fs::remove_all(out);
}

}  // namespace
