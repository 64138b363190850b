#include "sim/MecanumDrive.h"

#include <algorithm>
#include <cmath>

namespace slamsim::sim {

MecanumDrive::MecanumDrive(Scene& scene)
    : scene_(scene),
      kinematics_(scene.robot().kinematics()),
      max_wheel_speed_(scene.robot().max_wheel_speed) {}

core::WheelSpeeds MecanumDrive::command(const core::Twist2& twist) {
  core::WheelSpeeds wheels = kinematics_.inverse(twist);
  double fastest = 0.0;
  for (double w : wheels) fastest = std::max(fastest, std::abs(w));
  if (fastest > max_wheel_speed_) {
    for (double& w : wheels) w *= max_wheel_speed_ / fastest;
  }
  mjData* d = scene_.data();
  for (int i = 0; i < 4; ++i) d->ctrl[scene_.wheelActuator(i)] = wheels[i];
  return wheels;
}

}  // namespace slamsim::sim
