#include "slam_core/io/CarmenLogWriter.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "slam_core/geometry/TrajectoryInterpolation.h"

namespace slamsim::core {
namespace {

std::string suffix(double time) {
  char text[64];
  std::snprintf(text, sizeof(text), " %.6f slamsim %.6f\n", time, time);
  return text;
}

std::string param(const char* name, double value) {
  char text[128];
  std::snprintf(text, sizeof(text), "PARAM %s %.6f slamsim 0\n", name, value);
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
  const size_t n = scan.ranges.size();
  const double fov = n > 0 ? scan.angle_increment * static_cast<double>(n - 1) : 0.0;
  std::snprintf(text, sizeof(text), "ROBOTLASER1 0 %.6f %.6f %.6f %.3f 0.010 0 %zu", scan.angle_min,
                fov, scan.angle_increment, scan.range_max, n);
  line += text;
  for (double r : scan.ranges) {
    std::snprintf(text, sizeof(text), " %.3f", std::isfinite(r) ? r : scan.range_max);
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

CarmenLogWriter::CarmenLogWriter(std::function<void(const std::string&)> sink,
                                 double max_scan_duration,
                                 const std::optional<Pose2>& laser_in_base)
    : sink_(std::move(sink)), max_scan_duration_(max_scan_duration) {
  if (laser_in_base) {
    sink_(param("robot_frontlaser_offset", laser_in_base->x));
    sink_(param("robot_frontlaser_side_offset", laser_in_base->y));
    sink_(param("robot_frontlaser_angular_offset", laser_in_base->yaw));
  }
}

void CarmenLogWriter::write(const Odometry& o) {
  sink_(formatCarmenOdom(o.time, o.pose, o.velocity));
  last_written_ = o;
}

void CarmenLogWriter::writeHeldUpTo(double time) {
  while (!held_.empty() && held_.front().time <= time) {
    write(held_.front());
    held_.pop_front();
  }
}

void CarmenLogWriter::odometry(double time, const Pose2& pose, const Twist2& velocity) {
  held_.push_back({time, pose, velocity});
  // A scan still to come is stamped no earlier than this minus its duration.
  writeHeldUpTo(time - max_scan_duration_);
}

CarmenLogWriter::Odometry CarmenLogWriter::odometryAt(double time) const {
  std::optional<Odometry> before = last_written_;
  for (const Odometry& o : held_) {
    if (o.time <= time) {
      before = o;
      continue;
    }
    if (!before) return o;
    const double span = o.time - before->time;
    const double f = span > 0.0 ? (time - before->time) / span : 0.0;
    return {time, interpolate(before->pose, o.pose, f), before->velocity};
  }
  if (before) return {time, before->pose, before->velocity};
  return {time, Pose2{}, Twist2{}};
}

void CarmenLogWriter::laser(const LidarScan& scan, const Pose2& laser_in_base, const Pose2& truth) {
  const Odometry odom = odometryAt(scan.time);
  writeHeldUpTo(scan.time);
  sink_(formatCarmenRobotLaser(scan, odom.pose.compose(laser_in_base), odom.pose, odom.velocity));
  sink_(formatCarmenTruePos(scan.time, truth, odom.pose));
}

void CarmenLogWriter::flush() { writeHeldUpTo(std::numeric_limits<double>::infinity()); }

}  // namespace slamsim::core
