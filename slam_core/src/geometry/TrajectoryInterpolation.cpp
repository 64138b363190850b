#include "slam_core/geometry/TrajectoryInterpolation.h"

#include <algorithm>
#include <cmath>

namespace slamsim::core {

std::optional<StampedPose3> interpolate(const std::vector<StampedPose3>& trajectory, double time) {
  if (trajectory.empty() || time < trajectory.front().time || time > trajectory.back().time) {
    return std::nullopt;
  }
  const auto after = std::lower_bound(trajectory.begin(), trajectory.end(), time,
                                      [](const StampedPose3& p, double t) { return p.time < t; });
  if (after->time == time || after == trajectory.begin()) return *after;
  const StampedPose3& b = *after;
  const StampedPose3& a = *(after - 1);
  const double f = (time - a.time) / (b.time - a.time);
  StampedPose3 out;
  out.time = time;
  out.position = (1.0 - f) * a.position + f * b.position;
  out.orientation = a.orientation.slerp(f, b.orientation);
  return out;
}

Pose2 interpolate(const Pose2& a, const Pose2& b, double f) {
  return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y),
          normalizeAngle(a.yaw + f * normalizeAngle(b.yaw - a.yaw))};
}

Pose2 toPose2(const StampedPose3& pose) {
  const Eigen::Matrix3d R = pose.orientation.toRotationMatrix();
  return {pose.position.x(), pose.position.y(), std::atan2(R(1, 0), R(0, 0))};
}

StampedPose3 toPose3(const Pose2& pose, double time, double z) {
  StampedPose3 out;
  out.time = time;
  out.position = Eigen::Vector3d(pose.x, pose.y, z);
  out.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()));
  return out;
}

}  // namespace slamsim::core
