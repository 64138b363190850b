#pragma once

#include <optional>

#include "slam_core/geometry/Pose2.h"

namespace slamsim::viewer {

// Keys that drive the robot, each held down or not.
struct TeleopKeys {
  bool forward = false;     // W or up arrow
  bool backward = false;    // S or down arrow
  bool left = false;        // A: strafe left
  bool right = false;       // D: strafe right
  bool turn_left = false;   // Q or left arrow
  bool turn_right = false;  // E or right arrow
};

// A gamepad's sticks, each axis in [-1, 1] (GLFW's layout: left stick x/y, right stick x).
struct GamepadAxes {
  double left_x = 0.0;
  double left_y = 0.0;  // down is positive, as GLFW reports it
  double right_x = 0.0;
};

// Turns held keys and a gamepad into a body twist for the Mecanum robot: forward/back along
// x, strafe along y, turn about z. Keys give full speed; sticks give a share of it beyond a
// dead zone. The twist is the same for the same input, so a session records exact values.
class TeleopInput {
 public:
  TeleopInput(double speed, double yaw_rate) : speed_(speed), yaw_rate_(yaw_rate) {}

  // The twist for this input, or none while nothing is pressed or deflected (the route
  // follower keeps the robot until the first input).
  std::optional<core::Twist2> twist(const TeleopKeys& keys,
                                    const std::optional<GamepadAxes>& pad) const;

  double speed() const { return speed_; }
  double yawRate() const { return yaw_rate_; }

  // Sticks inside this deflection count as centred (worn sticks rest off centre).
  static constexpr double kDeadZone = 0.15;

 private:
  double speed_;     // m/s
  double yaw_rate_;  // rad/s
};

}  // namespace slamsim::viewer
