#pragma once

#include <array>
#include <cstdint>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/messages/WheelEncoderSample.h"
#include "slam_core/odometry/MecanumKinematics.h"

namespace slamsim::core {

// Dead reckoning from wheel encoder ticks: each sample's tick increments become wheel angle
// increments, Mecanum forward kinematics turns them into a body displacement, integrated at
// the midpoint heading.
class WheelOdometry {
 public:
  WheelOdometry(const MecanumKinematics& kinematics, const Pose2& start = {});

  // Integrates the motion since the previous sample (the first sample only sets the reference).
  void update(const WheelEncoderSample& sample);
  const Pose2& pose() const { return pose_; }
  // Body twist over the last increment (m/s, rad/s); zero before two samples.
  const Twist2& velocity() const { return velocity_; }

 private:
  MecanumKinematics kinematics_;
  Pose2 pose_;
  Twist2 velocity_;
  bool has_previous_ = false;
  double previous_time_ = 0.0;
  std::array<std::int64_t, 4> previous_ticks_{};
};

}  // namespace slamsim::core
