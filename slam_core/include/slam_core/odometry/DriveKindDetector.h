#pragma once

#include <optional>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/odometry/OdometryModel.h"

namespace slamsim::core {

// Tells from a base's wheel-odometry increments whether it is a differential drive: such a base
// only travels in directions it faces, while a Mecanum base also strafes. The increments are
// gathered into windows of 5 cm of travel (a direction of travel needs more than the few
// millimetres a fast odometry reports at a time; a reversal starts a new window); a window's
// sideways travel is its length times the sine of how far its chord points outside the range of
// headings the base passed through in it. After the first 20 windows (1 m of travel), a base
// whose sideways travel is at most 10 % of its travel is a differential drive, any other a
// Mecanum base, and the decision stands: later glitches (ACES's odometry jumps 0.34 m sideways
// once) cannot change it. Measured: the first metre of the Freiburg logs 0.23 % (Intel) and
// 0.29 % (ACES), no later metre above 0.7 % but the one with ACES's jump (19 %); the simulated
// Mecanum base 28 % over the metre in which it strafes across the corridor.
//
// A Mecanum base that does not strafe in its first metre passes for a differential drive: it
// moves like one, and nothing in its odometry tells the two apart (the simulated one measures
// 0.05 % over the first metre of the living-room loop, driven straight ahead). Where the run
// knows its robot, the robot says (EkfOdometry::setDrive).
class DriveKindDetector {
 public:
  void add(const Pose2& delta);
  // The decision, once made; nullopt before.
  std::optional<DriveKind> decided() const { return decided_; }
  // The fraction of the travel in the windows so far that went sideways.
  double sidewaysShare() const { return travel_ > 0.0 ? sideways_ / travel_ : 0.0; }

  static constexpr double kWindow = 0.05;        // m of travel per window
  static constexpr int kWindows = 20;            // windows before deciding
  static constexpr double kSidewaysShare = 0.1;  // of the travel, at most, for a differential

 private:
  void closeWindow(double chord);
  void resetWindow();

  Pose2 window_;          // the motion since the window started, in its start frame
  double heading_ = 0.0;  // unwrapped heading in the window, and its range
  double lowest_ = 0.0;
  double highest_ = 0.0;
  int direction_ = 0;  // +1 forwards, -1 backwards, 0 not yet known
  double travel_ = 0.0;
  double sideways_ = 0.0;
  int windows_ = 0;
  std::optional<DriveKind> decided_;
};

}  // namespace slamsim::core
