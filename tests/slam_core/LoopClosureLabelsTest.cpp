#include <gtest/gtest.h>

#include "slam_core/eval/LoopClosureLabels.h"

namespace slamsim::core {
namespace {

TEST(LoopClosureLabelsTest, ComparesEachClosureWithTheTrueRelativePose) {
  const std::vector<Pose2> truth = {{0, 0, 0}, {1, 0, M_PI / 2}, {1, 1, M_PI}};
  // Scan 2 seen from scan 0 is (1, 1, pi); from scan 1 it is (1, 0, pi/2).
  const std::vector<LoopClosure> closures = {
      {0, 2, {1.0, 1.0, M_PI}},         // exact
      {1, 2, {1.1, 0.05, M_PI / 2}},    // 11 cm off: within 15 cm
      {0, 2, {1.0, 1.0, M_PI - 0.06}},  // 3.4 degrees off: false
      {0, 2, {2.0, 1.0, M_PI}}};        // a metre off: false
  const LoopClosureLabels labels = labelLoopClosures(closures, truth);
  EXPECT_EQ(labels.accepted, 4u);
  EXPECT_EQ(labels.true_closures, 2u);
  EXPECT_EQ(labels.false_closures, 2u);
  EXPECT_DOUBLE_EQ(labels.precision, 0.5);
  EXPECT_EQ(labels.is_true, (std::vector<bool>{true, true, false, false}));
}

TEST(LoopClosureLabelsTest, NoClosureIsPerfectPrecision) {
  const LoopClosureLabels labels = labelLoopClosures({}, {{0, 0, 0}});
  EXPECT_EQ(labels.accepted, 0u);
  EXPECT_DOUBLE_EQ(labels.precision, 1.0);
}

TEST(LoopClosureLabelsTest, ClosureBeyondTheTruthIsAnError) {
  EXPECT_THROW(labelLoopClosures({{0, 5, {}}}, {{0, 0, 0}}), std::out_of_range);
}

}  // namespace
}  // namespace slamsim::core
