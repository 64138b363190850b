#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "SplitMix64.h"
#include "slam_core/odometry/DriveKindDetector.h"

namespace slamsim::core {
namespace {

// World poses of a base sampled every `dt` for `duration` seconds, moving with the body
// velocity `twist(t)` (integrated in 1 ms steps).
std::vector<Pose2> drive(const std::function<Twist2(double)>& twist, double duration, double dt) {
  std::vector<Pose2> poses{Pose2{1.0, -2.0, 0.4}};
  Pose2 pose = poses.front();
  const int steps_per_sample = static_cast<int>(std::lround(dt / 1e-3));
  for (int k = 1; k * dt <= duration + 1e-9; ++k) {
    for (int i = 0; i < steps_per_sample; ++i) {
      const Twist2 v = twist((k - 1) * dt + i * 1e-3);
      pose = pose.compose({v.vx * 1e-3, v.vy * 1e-3, v.wz * 1e-3});
    }
    poses.push_back(pose);
  }
  return poses;
}

// What a CARMEN log keeps of them: millimetres and milliradians, plus a little noise.
std::vector<Pose2> asLogged(std::vector<Pose2> poses) {
  test::SplitMix64 rng{7};
  for (Pose2& p : poses) {
    p.x = std::round(1000.0 * (p.x + 5e-4 * (rng.uniform() - 0.5))) / 1000.0;
    p.y = std::round(1000.0 * (p.y + 5e-4 * (rng.uniform() - 0.5))) / 1000.0;
    p.yaw = std::round(1000.0 * p.yaw) / 1000.0;
  }
  return poses;
}

// Feeds the increments between consecutive poses; returns the decision after each.
std::vector<std::optional<DriveKind>> detect(DriveKindDetector& detector,
                                             const std::vector<Pose2>& poses) {
  std::vector<std::optional<DriveKind>> decisions;
  for (size_t i = 1; i < poses.size(); ++i) {
    detector.add(poses[i - 1].between(poses[i]));
    decisions.push_back(detector.decided());
  }
  return decisions;
}

// A differential drive weaving along a path (it only ever drives along its heading), turning
// on the spot and reversing: at the encoder rate of the simulation (50 Hz) and as a CARMEN log
// keeps it (5 Hz, mm and mrad). Decided after 1 m of travel, not before.
TEST(DriveKindDetectorTest, DifferentialDriveNeverMovesSideways) {
  auto weave = [](double t) {
    if (t > 1.0 && t < 1.5) return Twist2{0.0, 0.0, 1.0};  // on the spot
    const double v = t > 1.5 && t < 3.0 ? -0.3 : 0.4;      // reversing for a while
    return Twist2{v, 0.0, 0.6 * std::sin(1.3 * t)};
  };
  for (const auto& poses : {drive(weave, 10.0, 0.02), asLogged(drive(weave, 10.0, 0.2))}) {
    DriveKindDetector detector;
    const std::vector<std::optional<DriveKind>> decisions = detect(detector, poses);
    EXPECT_EQ(decisions.back(), DriveKind::kDifferential);
    EXPECT_LT(detector.sidewaysShare(), 0.02);
    double travelled = 0.0;
    for (size_t i = 0; i < decisions.size(); ++i) {
      travelled += poses[i].distanceTo(poses[i + 1]);
      if (travelled < 0.95) {
        EXPECT_FALSE(decisions[i].has_value()) << travelled;
      }
      if (travelled > 2.0) {
        EXPECT_TRUE(decisions[i].has_value()) << travelled;
      }
    }
  }
}

// A Mecanum base strafing part of the time (a square with a fixed heading: forward, left,
// back, right) and one crabbing at 30 degrees while it turns slowly.
TEST(DriveKindDetectorTest, MecanumBaseMovesSideways) {
  auto square = [](double t) {
    const int side = static_cast<int>(t / 1.25) % 4;
    const double v = 0.4;
    return side == 0   ? Twist2{v, 0.0, 0.0}
           : side == 1 ? Twist2{0.0, v, 0.0}
           : side == 2 ? Twist2{-v, 0.0, 0.0}
                       : Twist2{0.0, -v, 0.0};
  };
  auto crab = [](double) { return Twist2{0.4 * std::cos(0.52), 0.4 * std::sin(0.52), 0.1}; };
  for (const auto& poses :
       {drive(square, 10.0, 0.02), drive(crab, 10.0, 0.02), asLogged(drive(square, 10.0, 0.2))}) {
    DriveKindDetector detector;
    EXPECT_EQ(detect(detector, poses).back(), DriveKind::kMecanum);
    EXPECT_GT(detector.sidewaysShare(), 0.2);
  }
}

// The limit of telling from the odometry: a Mecanum base that drives only forwards in its first
// metre moves like a differential drive, and is taken for one.
TEST(DriveKindDetectorTest, MecanumBaseDrivingForwardPassesForDifferential) {
  auto forward = [](double t) { return Twist2{0.4, t > 4.0 ? 0.4 : 0.0, 0.0}; };
  DriveKindDetector detector;
  EXPECT_EQ(detect(detector, drive(forward, 8.0, 0.02)).back(), DriveKind::kDifferential);
}

// A base at rest, or turning on the spot, shows no direction of travel: nothing is decided.
TEST(DriveKindDetectorTest, NoTravelNoDecision) {
  DriveKindDetector detector;
  for (int i = 0; i < 1000; ++i) detector.add({0.0, 0.0, i % 2 ? 0.01 : 0.0});
  EXPECT_FALSE(detector.decided().has_value());
  EXPECT_EQ(detector.sidewaysShare(), 0.0);
}

}  // namespace
}  // namespace slamsim::core
