#pragma once

#include <optional>

#include "slam_core/geometry/Pose2.h"

namespace slamsim::core {

// The robot's wheel odometry at `time`: its integrated pose in the odometry frame (any frame;
// pipelines use increments only) and, when the source knows it, its body velocity.
struct OdometryReading {
  // The kind's name in files and messages, its description, and its SLAM input log tag.
  static constexpr const char* kKindName = "odometry";
  static constexpr const char* kKindDescription = "wheel odometry";
  static constexpr char kLogTag = 'O';
  double time = 0.0;
  Pose2 pose;
  std::optional<Twist2> velocity;

  // When it was measured.
  double stamp() const { return time; }

  // Every member, in the order the SLAM input log stores them.
  template <class Self, class Visit>
  static void fields(Self& s, Visit& visit) {
    visit(s.time);
    visit(s.pose);
    visit(s.velocity);
  }
};

}  // namespace slamsim::core
