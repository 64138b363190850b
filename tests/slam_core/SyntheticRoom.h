#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/messages/LidarScan.h"

namespace slamsim::core::test {

// A ray from (x, y) at `angle`: the distance to the nearest of the segments offered to it
// (infinite while none is hit). The ray caster of the synthetic scenes.
class Ray {
 public:
  Ray(double x, double y, double angle)
      : x_(x), y_(y), dx_(std::cos(angle)), dy_(std::sin(angle)) {}
  void segment(double ax, double ay, double bx, double by) {
    const double ex = bx - ax, ey = by - ay;
    const double den = dx_ * ey - dy_ * ex;
    if (std::abs(den) < 1e-12) return;
    const double t = ((ax - x_) * ey - (ay - y_) * ex) / den;
    const double u = ((ax - x_) * dy_ - (ay - y_) * dx_) / den;
    if (t > 0 && u >= 0 && u <= 1) best_ = std::min(best_, t);
  }
  double nearest() const { return best_; }

 private:
  double x_, y_, dx_, dy_;
  double best_ = std::numeric_limits<double>::infinity();
};

// Ray casting in a 6 x 4 m room with a 1 x 0.5 m box: the synthetic fixture of the scan
// matching and fusion tests.
inline double castRoom(double x, double y, double angle) {
  Ray ray(x, y, angle);
  ray.segment(0, 0, 6, 0);
  ray.segment(6, 0, 6, 4);
  ray.segment(6, 4, 0, 4);
  ray.segment(0, 4, 0, 0);
  ray.segment(4, 1, 5, 1);
  ray.segment(5, 1, 5, 1.5);
  ray.segment(5, 1.5, 4, 1.5);
  ray.segment(4, 1.5, 4, 1);
  return ray.nearest();
}

// A scan of the room; beam i is measured from sensorPose(i) (a moving sensor) at
// start_time + i * beam_period.
inline LidarScan timedRoomScan(const std::function<Pose2(int)>& sensor_pose, double start_time,
                               double beam_period, int beams = 360) {
  LidarScan scan;
  scan.time = start_time;
  scan.angle_min = -M_PI;
  scan.angle_increment = 2 * M_PI / beams;
  scan.range_max = 12.0;
  for (int i = 0; i < beams; ++i) {
    const Pose2 pose = sensor_pose(i);
    scan.ranges.push_back(
        castRoom(pose.x, pose.y, pose.yaw + scan.angle_min + i * scan.angle_increment));
    scan.beam_time.push_back(i * beam_period);
  }
  return scan;
}

// A scan of the room from a sensor at rest (no beam timing).
inline LidarScan roomScanAt(const Pose2& pose, int beams = 360) {
  LidarScan scan = timedRoomScan([&](int) { return pose; }, 0.0, 0.0, beams);
  scan.beam_time.clear();
  return scan;
}

// The scan's returns as points in the sensor frame.
inline std::vector<Eigen::Vector2d> sensorPoints(const LidarScan& scan) {
  std::vector<Eigen::Vector2d> points;
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const double range = scan.ranges[i];
    if (!std::isfinite(range)) continue;
    const double angle = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    points.emplace_back(range * std::cos(angle), range * std::sin(angle));
  }
  return points;
}

// Points seen from `pose`, in the frame `pose` is given in.
inline std::vector<Eigen::Vector2d> inMapFrame(const std::vector<Eigen::Vector2d>& points,
                                               const Pose2& pose) {
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector2d& p : points) {
    const Pose2 q = pose.compose({p.x(), p.y(), 0.0});
    out.emplace_back(q.x, q.y);
  }
  return out;
}

}  // namespace slamsim::core::test
