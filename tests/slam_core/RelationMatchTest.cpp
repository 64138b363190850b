#include <gtest/gtest.h>

#include "slam_core/eval/RelationMatch.h"

namespace slamsim::core {
namespace {

Relation relation(double t1, double t2) { return {t1, t2, Pose2{1.0, 0.0, 0.0}}; }

TEST(RelationMatchTest, ExactStampsNameTheirScans) {
  const std::vector<double> stamps = {10.0, 10.1, 10.2, 10.3};
  const RelationMatch m = matchRelations({relation(10.0, 10.2), relation(10.1, 10.3)}, stamps, 0.0);
  ASSERT_EQ(m.matched.size(), 2u);
  EXPECT_EQ(m.matched[0].first, 0u);
  EXPECT_EQ(m.matched[0].second, 2u);
  EXPECT_EQ(m.matched[1].first, 1u);
  EXPECT_EQ(m.matched[1].second, 3u);
  EXPECT_EQ(m.in_file, 2u);
  EXPECT_EQ(m.unmatched, 0u);
  EXPECT_EQ(m.max_offset, 0.0);
  EXPECT_EQ(m.usedFraction(), 1.0);
}

// A file written with five decimals names the same scans as the microsecond stamps.
TEST(RelationMatchTest, RoundedStampsNameTheNearestScan) {
  const std::vector<double> stamps = {976052857.337530, 976052857.348896, 976052857.542231};
  const RelationMatch m =
      matchRelations({relation(976052857.33753, 976052857.5422)}, stamps, 0.001);
  ASSERT_EQ(m.matched.size(), 1u);
  EXPECT_EQ(m.matched[0].first, 0u);
  EXPECT_EQ(m.matched[0].second, 2u);
  EXPECT_NEAR(m.max_offset, 31e-6, 1e-6);
}

TEST(RelationMatchTest, StampsBeyondTheToleranceAreCountedUnmatched) {
  const std::vector<double> stamps = {1.0, 2.0, 3.0};
  const RelationMatch m = matchRelations(
      {relation(1.0, 2.0005), relation(1.0, 2.002), relation(70.0, 71.0)}, stamps, 0.001);
  EXPECT_EQ(m.matched.size(), 1u);
  EXPECT_EQ(m.unmatched, 2u);
  EXPECT_NEAR(m.usedFraction(), 1.0 / 3.0, 1e-12);
}

// Intel's stamps go backwards in places: the lookup must not assume sorted stamps, and it
// returns the scan's index in file order.
TEST(RelationMatchTest, StampsOutOfOrderAreFound) {
  const std::vector<double> stamps = {5.0, 4.2, 6.0, 5.5, 4.9};
  const RelationMatch m = matchRelations({relation(4.2, 5.5), relation(4.9, 6.0)}, stamps, 1e-6);
  ASSERT_EQ(m.matched.size(), 2u);
  EXPECT_EQ(m.matched[0].first, 1u);
  EXPECT_EQ(m.matched[0].second, 3u);
  EXPECT_EQ(m.matched[1].first, 4u);
  EXPECT_EQ(m.matched[1].second, 2u);
}

// Two scans under the tolerance apart (Intel has them 6 us apart): the nearer is named.
TEST(RelationMatchTest, TheNearerOfTwoCloseScansWins) {
  const std::vector<double> stamps = {100.0, 100.0004, 100.1};
  const RelationMatch m =
      matchRelations({relation(100.0003, 100.1), relation(100.0001, 100.1)}, stamps, 0.001);
  ASSERT_EQ(m.matched.size(), 2u);
  EXPECT_EQ(m.matched[0].first, 1u);
  EXPECT_EQ(m.matched[1].first, 0u);
}

// A stamp the log repeats names two scans; nothing says which one the ground truth was made
// for, so the relation is left out and counted, whichever side of the repeat it falls on.
TEST(RelationMatchTest, RepeatedStampIsAmbiguous) {
  const std::vector<double> stamps = {1.0, 2.0, 2.0, 3.0};
  const RelationMatch m = matchRelations(
      {relation(1.0, 2.0), relation(1.0, 2.0002), relation(1.0, 1.9998), relation(1.0, 3.0)},
      stamps, 0.001);
  EXPECT_EQ(m.matched.size(), 1u);
  EXPECT_EQ(m.ambiguous, 3u);
  EXPECT_EQ(m.unmatched, 0u);
}

TEST(RelationMatchTest, NoScansMatchNothing) {
  const RelationMatch m = matchRelations({relation(1.0, 2.0)}, {}, 0.001);
  EXPECT_EQ(m.matched.size(), 0u);
  EXPECT_EQ(m.unmatched, 1u);
  EXPECT_EQ(m.usedFraction(), 0.0);
}

}  // namespace
}  // namespace slamsim::core
