#pragma once

#include <array>

#include "slam_core/geometry/Pose2.h"

namespace slamsim::core {

// Wheel order used everywhere in slamsim: front-left, front-right, rear-left, rear-right.
enum WheelIndex { kFrontLeft = 0, kFrontRight = 1, kRearLeft = 2, kRearRight = 3 };
using WheelSpeeds = std::array<double, 4>;  // rad/s, positive drives the robot forward

// Kinematics of a Mecanum platform in X arrangement (rollers of the front-left and rear-right
// wheels run along (1,-1) at the contact patch). lx is the half wheelbase, ly the half track.
class MecanumKinematics {
 public:
  MecanumKinematics(double wheel_radius, double lx, double ly);

  // Wheel speeds that realise a body twist when no roller slips.
  WheelSpeeds inverse(const Twist2& twist) const;
  // Body twist of the least-squares fit to four wheel speeds (exact when they are consistent).
  Twist2 forward(const WheelSpeeds& wheels) const;

  double wheelRadius() const { return wheel_radius_; }
  double lx() const { return lx_; }
  double ly() const { return ly_; }

 private:
  double wheel_radius_;
  double lx_;
  double ly_;
};

}  // namespace slamsim::core
