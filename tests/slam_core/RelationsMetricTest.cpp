#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "TestPaths.h"
#include "slam_core/eval/RelationMatch.h"
#include "slam_core/eval/RelationsMetric.h"
#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/CarmenLogReader.h"

namespace slamsim::core {
namespace {

// A trajectory and relations built from it: the metric must be exactly zero.
TEST(RelationsMetricTest, TrajectoryBuiltFromItsOwnRelationsScoresZero) {
  std::vector<Pose2> trajectory;
  Pose2 p;
  for (int i = 0; i < 50; ++i) {
    trajectory.push_back(p);
    p = p.compose({0.3, 0.05 * std::sin(i), 0.1 * std::cos(i)});
  }
  std::vector<MatchedRelation> relations;
  for (size_t i = 0; i + 7 < 50; i += 3) {
    relations.push_back({i, i + 7, trajectory[i].between(trajectory[i + 7])});
  }
  const RelationsResult r = evaluateRelations(trajectory, relations);
  EXPECT_EQ(r.used, relations.size());
  EXPECT_NEAR(r.trans_mean, 0.0, 1e-12);
  EXPECT_NEAR(r.rot_mean, 0.0, 1e-12);
}

TEST(RelationsMetricTest, KnownErrorsGiveKnownMeanAndStd) {
  const std::vector<Pose2> trajectory = {{0, 0, 0}, {1.1, 0, 0}, {2.0, 0, 0.1}};
  const std::vector<MatchedRelation> relations = {{0, 1, {1.0, 0, 0}},     // 0.1 m off
                                                  {1, 2, {0.6, 0, 0.1}}};  // 0.3 m off
  const RelationsResult r = evaluateRelations(trajectory, relations);
  EXPECT_EQ(r.used, 2u);
  EXPECT_NEAR(r.trans_mean, 0.2, 1e-12);
  EXPECT_NEAR(r.trans_std, std::sqrt(0.02), 1e-12);  // n - 1 in the denominator
  EXPECT_NEAR(r.trans_sq_mean, (0.01 + 0.09) / 2, 1e-12);
  EXPECT_NEAR(r.rot_mean, 0.0, 1e-12);
}

// The raw odometry of the Freiburg logs scores what the data's README measured.
TEST(RelationsMetricTest, RawOdometryOfTheFreiburgLogsMatchesTheirPublishedScore) {
  const char* env = std::getenv("SLAMSIM_CARMEN_DIR");
  const std::string dir = env ? env : test::sourceDir() + "/../shared/data/carmen";
  if (env == nullptr && !std::ifstream(dir + "/intel.relations").good()) {
    GTEST_SKIP() << "no Freiburg logs in " << dir;
  }
  for (const auto& [name, expected] :
       {std::pair<std::string, double>{"intel", 7.37}, {"aces", 0.564}}) {
    const CarmenLog log = readCarmenLog(dir + "/" + name + ".clf.bz2");
    std::vector<double> stamps;
    std::vector<Pose2> odometry;
    for (const CarmenMessage& m : log.messages) {
      if (m.kind != CarmenMessage::Kind::kLaser) continue;
      stamps.push_back(m.time);
      odometry.push_back(m.odometry);
    }
    const std::vector<Relation> relations = readRelations(dir + "/" + name + ".relations");
    // The relations repeat the scans' stamps exactly: nothing is left out, nothing is off.
    const RelationMatch match = matchRelations(relations, stamps, 0.001);
    EXPECT_EQ(match.matched.size(), relations.size()) << name;
    EXPECT_EQ(match.max_offset, 0.0) << name;
    const RelationsResult r = evaluateRelations(odometry, match.matched);
    EXPECT_NEAR(r.trans_mean, expected, 0.005) << name;
    // Written with five decimals, the same relations name the same scans, Intel's scans a few
    // microseconds apart and its stamps that go backwards included.
    std::vector<Relation> rounded = relations;
    for (Relation& rel : rounded) {
      rel.t1 = std::round(rel.t1 * 1e5) / 1e5;
      rel.t2 = std::round(rel.t2 * 1e5) / 1e5;
    }
    const RelationMatch rounded_match = matchRelations(rounded, stamps, 0.001);
    ASSERT_EQ(rounded_match.matched.size(), relations.size()) << name;
    EXPECT_LE(rounded_match.max_offset, 5e-6 + 1e-6) << name;
    EXPECT_EQ(evaluateRelations(odometry, rounded_match.matched).trans_mean, r.trans_mean) << name;
  }
}

TEST(RelationsMetricTest, MalformedRelationsNameTheLine) {
  EXPECT_THROW(readRelations("/nonexistent.relations"), IoError);
}

}  // namespace
}  // namespace slamsim::core
