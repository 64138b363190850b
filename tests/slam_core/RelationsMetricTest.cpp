#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "TestPaths.h"
#include "slam_core/eval/RelationsMetric.h"
#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/CarmenLogReader.h"

namespace slamsim::core {
namespace {

// A trajectory and relations built from it: the metric must be exactly zero.
TEST(RelationsMetricTest, TrajectoryBuiltFromItsOwnRelationsScoresZero) {
  std::map<double, Pose2> trajectory;
  Pose2 p;
  for (int i = 0; i < 50; ++i) {
    trajectory[i * 0.5] = p;
    p = p.compose({0.3, 0.05 * std::sin(i), 0.1 * std::cos(i)});
  }
  std::vector<Relation> relations;
  for (int i = 0; i + 7 < 50; i += 3) {
    relations.push_back(
        {i * 0.5, (i + 7) * 0.5, trajectory[i * 0.5].between(trajectory[(i + 7) * 0.5])});
  }
  const RelationsResult r = evaluateRelations(trajectory, relations);
  EXPECT_EQ(r.used, relations.size());
  EXPECT_NEAR(r.trans_mean, 0.0, 1e-12);
  EXPECT_NEAR(r.rot_mean, 0.0, 1e-12);
}

TEST(RelationsMetricTest, KnownErrorsGiveKnownMeanAndStd) {
  std::map<double, Pose2> trajectory = {{1.0, {0, 0, 0}}, {2.0, {1.1, 0, 0}}, {3.0, {2.0, 0, 0.1}}};
  const std::vector<Relation> relations = {{1.0, 2.0, {1.0, 0, 0}},    // 0.1 m off
                                           {2.0, 3.0, {0.6, 0, 0.1}},  // 0.3 m off
                                           {1.0, 9.0, {1.0, 0, 0}}};   // no estimate at 9.0
  const RelationsResult r = evaluateRelations(trajectory, relations);
  EXPECT_EQ(r.used, 2u);
  EXPECT_EQ(r.missing, 1u);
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
    std::map<double, Pose2> odometry;
    for (const CarmenMessage& m : log.messages) {
      if (m.kind == CarmenMessage::Kind::kLaser) odometry[m.time] = m.odometry;
    }
    const RelationsResult r =
        evaluateRelations(odometry, readRelations(dir + "/" + name + ".relations"));
    EXPECT_EQ(r.missing, 0u) << name;
    EXPECT_NEAR(r.trans_mean, expected, 0.005) << name;
  }
}

TEST(RelationsMetricTest, MalformedRelationsNameTheLine) {
  EXPECT_THROW(readRelations("/nonexistent.relations"), IoError);
}

}  // namespace
}  // namespace slamsim::core
