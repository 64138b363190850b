#include "slam_core/io/CarmenLog.h"

#include <cmath>
#include <cstdio>

namespace slamsim::core {
namespace {

std::string suffix(double time) {
  char text[64];
  std::snprintf(text, sizeof(text), " %.6f slamsim %.6f\n", time, time);
  return text;
}

}  // namespace

std::string formatCarmenOdom(double time, const Pose2& odom, const Twist2& velocity) {
  char text[160];
  std::snprintf(text, sizeof(text), "ODOM %.6f %.6f %.6f %.6f %.6f 0.000000", odom.x, odom.y,
                odom.yaw, std::hypot(velocity.vx, velocity.vy), velocity.wz);
  return text + suffix(time);
}

std::string formatCarmenRobotLaser(const LidarScan& scan, const Pose2& laser, const Pose2& robot,
                                   const Twist2& velocity) {
  std::string line;
  line.reserve(32 + scan.ranges.size() * 7);
  char text[256];
  const double fov = scan.angle_increment * static_cast<double>(scan.ranges.size());
  std::snprintf(text, sizeof(text), "ROBOTLASER1 0 %.6f %.6f %.6f %.3f 0.010 0 %zu", scan.angle_min,
                fov, scan.angle_increment, scan.range_max, scan.ranges.size());
  line += text;
  for (double r : scan.ranges) {
    std::snprintf(text, sizeof(text), " %.3f", std::isfinite(r) ? r : 0.0);
    line += text;
  }
  std::snprintf(text, sizeof(text), " 0 %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f 0.000 0.000 0.000",
                laser.x, laser.y, laser.yaw, robot.x, robot.y, robot.yaw,
                std::hypot(velocity.vx, velocity.vy), velocity.wz);
  line += text;
  return line + suffix(scan.time);
}

std::string formatCarmenTruePos(double time, const Pose2& truth, const Pose2& odom) {
  char text[200];
  std::snprintf(text, sizeof(text), "TRUEPOS %.6f %.6f %.6f %.6f %.6f %.6f", truth.x, truth.y,
                truth.yaw, odom.x, odom.y, odom.yaw);
  return text + suffix(time);
}

}  // namespace slamsim::core
