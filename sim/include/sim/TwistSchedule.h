#pragma once

#include <vector>

#include "slam_core/geometry/Pose2.h"

namespace slamsim::sim {

// One drive command: the body twist the robot is asked for from `time` on, until the next.
struct TimedTwist {
  double time = 0.0;  // s of simulated time
  core::Twist2 twist;
};

// A scenario's `drive.commands`: body twists held from their times, as a hand-driven session
// recorded them. Before the first command the robot is asked to stand still. The commands'
// times are control ticks, so a replay takes each one up at the tick it was given at.
class TwistSchedule {
 public:
  // Throws std::invalid_argument when the times are not strictly increasing.
  explicit TwistSchedule(std::vector<TimedTwist> commands);

  // The twist in force at `time`. Tolerates the rounding of a tick time written as text.
  core::Twist2 at(double time);

  const std::vector<TimedTwist>& commands() const { return commands_; }

 private:
  std::vector<TimedTwist> commands_;
  size_t next_ = 0;  // first command not yet in force; times only move forward
  core::Twist2 current_;
};

}  // namespace slamsim::sim
