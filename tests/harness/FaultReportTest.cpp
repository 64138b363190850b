#include <gtest/gtest.h>

#include "harness/faults/FaultReport.h"

namespace slamsim::harness {
namespace {

// Truth at the origin; the estimate is off by 0.1 m before 10 s, 1 m from 10 to 20 s and
// 0.2 m after, one pose per second.
std::vector<core::PosePair> steps() {
  std::vector<core::PosePair> pairs;
  for (int t = 0; t < 40; ++t) {
    const double error = t < 10 ? 0.1 : t < 20 ? 1.0 : 0.2;
    pairs.push_back({static_cast<double>(t), core::Pose2{0.0, error, 0.01}, core::Pose2{}});
  }
  return pairs;
}

TEST(FaultReportTest, WindowErrorsCoverHalfOpenIntervals) {
  const WindowErrors e = windowErrors(steps(), 10.0, 20.0);
  EXPECT_EQ(e.poses, 10u);
  EXPECT_DOUBLE_EQ(e.position_rmse, 1.0);
  EXPECT_DOUBLE_EQ(e.position_max, 1.0);
  EXPECT_NEAR(e.yaw_rmse, 0.01, 1e-15);
  const WindowErrors mixed = windowErrors(steps(), 18.0, 22.0);
  EXPECT_EQ(mixed.poses, 4u);
  EXPECT_NEAR(mixed.position_rmse, std::sqrt((2 * 1.0 + 2 * 0.04) / 4), 1e-12);
  EXPECT_EQ(windowErrors(steps(), 50.0, 60.0).poses, 0u);
}

TEST(FaultReportTest, OutcomesGiveTheErrorBeforeDuringAndAfter) {
  FaultPlan plan;
  Fault f;
  f.name = "dark";
  f.start = 10.0;
  f.end = 20.0;
  f.settle = 5.0;
  plan.faults.push_back(f);
  const std::vector<core::PosePair> pairs = steps();
  const std::vector<FaultOutcome> out = assessFaults(plan, {42}, {}, &pairs, nullptr);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].affected, 42);
  ASSERT_TRUE(out[0].final_estimate);
  EXPECT_FALSE(out[0].online_estimate);
  EXPECT_EQ(out[0].final_estimate->before.poses, 5u);
  EXPECT_NEAR(out[0].final_estimate->before.position_rmse, 0.1, 1e-12);
  EXPECT_NEAR(out[0].final_estimate->during.position_rmse, 1.0, 1e-12);
  EXPECT_NEAR(out[0].final_estimate->after.position_rmse, 0.2, 1e-12);
  const nlohmann::ordered_json j = out[0].toJson();
  EXPECT_EQ(j["type"], "lidar_blackout");
  EXPECT_EQ(j["slam"]["after"]["poses"], 5);
  EXPECT_FALSE(j.contains("slam_online"));
  EXPECT_FALSE(j.contains("largest_jump_m"));  // only odometry faults move the odometry
}

TEST(FaultReportTest, OdometryFaultsReportTheirLargestJump) {
  FaultPlan plan;
  Fault f;
  f.type = FaultType::kOdometryStall;
  plan.faults.push_back(f);
  const std::vector<FaultOutcome> out = assessFaults(plan, {4}, {{0.5, 1.5}}, nullptr, nullptr);
  const nlohmann::ordered_json j = out[0].toJson();
  EXPECT_EQ(j["type"], "odometry_stall");
  EXPECT_EQ(j["affected_messages"], 4);
  EXPECT_EQ(j["largest_jump_m"], 0.5);
  EXPECT_EQ(j["largest_jump_rad"], 1.5);
}

TEST(FaultReportTest, WithoutSlamOnlyTheCountsAreReported) {
  FaultPlan plan;
  plan.faults.push_back(Fault{});
  const std::vector<FaultOutcome> out = assessFaults(plan, {3}, {}, nullptr, nullptr);
  EXPECT_FALSE(out[0].toJson().contains("slam"));
  EXPECT_EQ(out[0].toJson()["affected_messages"], 3);
}

}  // namespace
}  // namespace slamsim::harness
