// The reproduction's point sets: every point of both modes must be a valid run, so that
// a long study cannot stop on a rejected configuration after hours of work.
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include "enskog/reproduce/study_run.hpp"
#include "enskog/reproduce/ye2005_study.hpp"
#include "enskog/sweep/sweep_spec.hpp"

namespace {

using enskog::reproduce::detail::make_study;
using enskog::reproduce::detail::study_points;

TEST(Ye2005Study, EveryQuickPointIsAValidRun) {
  const auto spec = enskog::make_sweep("quick", toml::table{}, study_points(make_study(false)), 1);
  EXPECT_GT(spec.points.size(), 50u);
}

TEST(Ye2005Study, EveryFullPointIsAValidRun) {
  const auto study = make_study(true);
  ASSERT_EQ(study.phis.size(), 12u);
  EXPECT_LE(study.phis.back(), 0.6);  // a random start's limit: 0.05 * 12 rounds above it
  const auto spec = enskog::make_sweep("full", toml::table{}, study_points(study), 1);
  EXPECT_GT(spec.points.size(), 100u);
}

// A study's seed moves every point's run.seed, the Fig. 7 starts' too, and nothing else.
TEST(Ye2005Study, StudySeedMovesEveryPointsSeed) {
  const auto points = study_points(make_study(false));
  const auto same = enskog::reproduce::with_study_seed(points, 1);
  const auto moved = enskog::reproduce::with_study_seed(points, 11);
  ASSERT_EQ(moved.size(), points.size());
  std::size_t seeds = 0;
  for (std::size_t p = 0; p < points.size(); ++p) {
    ASSERT_EQ(same[p].values, points[p].values) << points[p].name;
    ASSERT_EQ(moved[p].values.size(), points[p].values.size());
    for (std::size_t k = 0; k < points[p].values.size(); ++k) {
      const auto& [key, value] = points[p].values[k];
      if (key == "run.seed") {
        EXPECT_EQ(std::stoull(moved[p].values[k].second), std::stoull(value) + 10) << points[p].name;
        ++seeds;
      } else {
        EXPECT_EQ(moved[p].values[k], points[p].values[k]) << points[p].name;
      }
    }
  }
  EXPECT_EQ(seeds, points.size());  // every point names its seed
}

}  // namespace
