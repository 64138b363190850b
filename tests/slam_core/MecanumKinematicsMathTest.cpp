#include <gtest/gtest.h>

#include "slam_core/odometry/MecanumKinematics.h"

namespace slamsim::core {
namespace {

const MecanumKinematics kRobot(0.04, 0.10, 0.145);

TEST(MecanumKinematicsMathTest, ForwardDrivesAllWheelsEqually) {
  const WheelSpeeds w = kRobot.inverse({0.4, 0.0, 0.0});
  for (double s : w) EXPECT_DOUBLE_EQ(s, 10.0);
}

TEST(MecanumKinematicsMathTest, StrafeLeftSpinsDiagonalPairsOpposite) {
  const WheelSpeeds w = kRobot.inverse({0.0, 0.4, 0.0});
  EXPECT_DOUBLE_EQ(w[kFrontLeft], -10.0);
  EXPECT_DOUBLE_EQ(w[kFrontRight], 10.0);
  EXPECT_DOUBLE_EQ(w[kRearLeft], 10.0);
  EXPECT_DOUBLE_EQ(w[kRearRight], -10.0);
}

TEST(MecanumKinematicsMathTest, RotationUsesLxPlusLy) {
  const WheelSpeeds w = kRobot.inverse({0.0, 0.0, 1.0});
  EXPECT_DOUBLE_EQ(w[kFrontLeft], -0.245 / 0.04);
  EXPECT_DOUBLE_EQ(w[kRearRight], 0.245 / 0.04);
}

TEST(MecanumKinematicsMathTest, ForwardInvertsInverse) {
  const Twist2 t{0.31, -0.12, 0.8};
  const Twist2 back = kRobot.forward(kRobot.inverse(t));
  EXPECT_NEAR(back.vx, t.vx, 1e-12);
  EXPECT_NEAR(back.vy, t.vy, 1e-12);
  EXPECT_NEAR(back.wz, t.wz, 1e-12);
}

TEST(MecanumKinematicsMathTest, RejectsNonPositiveGeometry) {
  EXPECT_THROW(MecanumKinematics(0.0, 0.1, 0.1), std::invalid_argument);
  EXPECT_THROW(MecanumKinematics(0.04, -0.1, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace slamsim::core
