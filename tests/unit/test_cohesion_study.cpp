// The cohesion study's point sets: every point of both modes is a valid run (so a long
// study cannot stop on a rejected configuration), the names are unique, and w spans at
// least seven decades from the paper's 6.25e-8.
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "enskog/reproduce/cohesion_study.hpp"
#include "enskog/sweep/sweep_spec.hpp"

namespace {

using namespace enskog::reproduce::detail;

double value_of(const enskog::NamedPoint& p, const std::string& key) {
  for (const auto& [k, v] : p.values)
    if (k == key) return std::stod(v);
  return std::nan("");
}

TEST(CohesionStudy, EveryPointOfBothModesIsAValidRunWithAUniqueName) {
  for (const bool full : {false, true}) {
    const auto study = make_cohesion_study(full);
    const auto points = cohesion_points(study);
    const auto spec = enskog::make_sweep(full ? "full" : "quick", toml::table{}, points, 1);
    EXPECT_EQ(spec.points.size(), points.size());
    std::set<std::string> names;
    double w_min = 1e300, w_max = 0.0;
    for (const auto& p : points) {
      EXPECT_TRUE(names.insert(p.name).second) << p.name;
      // w = A d / (12 Z0 T) with d = 2.
      const double w = value_of(p, "contact.hamaker") * 2.0 / (12.0 * 8e-6 * value_of(p, "drive.temperature"));
      if (w > 0.0) w_min = std::min(w_min, w), w_max = std::max(w_max, w);
    }
    EXPECT_NEAR(w_min, 6.25e-8, 1e-12);
    EXPECT_GE(std::log10(w_max / w_min), 7.0 - 1e-9);
  }
}

}  // namespace
