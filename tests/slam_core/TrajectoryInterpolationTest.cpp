#include <gtest/gtest.h>

#include <cmath>

#include "slam_core/geometry/TrajectoryInterpolation.h"

namespace slamsim::core {
namespace {

TEST(TrajectoryInterpolationTest, MidpointOfTwoPosesIncludingRotation) {
  const std::vector<StampedPose3> t = {toPose3({0, 0, 0.0}, 1.0), toPose3({2, 4, 1.0}, 3.0)};
  const auto mid = interpolate(t, 2.0);
  ASSERT_TRUE(mid.has_value());
  const Pose2 p = toPose2(*mid);
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 2.0, 1e-12);
  EXPECT_NEAR(p.yaw, 0.5, 1e-12);
  EXPECT_FALSE(interpolate(t, 0.5).has_value());  // no extrapolation
  EXPECT_FALSE(interpolate(t, 3.5).has_value());
  EXPECT_NEAR(toPose2(*interpolate(t, 3.0)).x, 2.0, 1e-12);
}

TEST(TrajectoryInterpolationTest, YawTakesTheShortArcAcrossPi) {
  const Pose2 p = interpolate(Pose2{0, 0, M_PI - 0.1}, Pose2{0, 0, -M_PI + 0.1}, 0.5);
  EXPECT_NEAR(std::abs(p.yaw), M_PI, 1e-12);
  const std::vector<StampedPose3> t = {toPose3({0, 0, M_PI - 0.1}, 0.0),
                                       toPose3({0, 0, -M_PI + 0.1}, 1.0)};
  EXPECT_NEAR(std::abs(toPose2(*interpolate(t, 0.5)).yaw), M_PI, 1e-9);
}

}  // namespace
}  // namespace slamsim::core
