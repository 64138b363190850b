#pragma once

#include <Eigen/Core>
#include <vector>

#include "sim/MovingObstacle.h"
#include "slam_core/geometry/Pose2.h"

namespace slamsim::sim {

// Where a moving obstacle is at a given simulated time: it stands at the point `offset` metres
// along its path until `start_time`, then walks on at `speed`, facing where it goes. A loop's
// cycle is the polyline closed back to its first waypoint; a back-and-forth cycle is the path
// out and back, turning on the spot at either end. The pose depends on the time alone, never on
// the steps before it, so every run (and every step size) places it alike.
class ObstaclePath {
 public:
  // The obstacle's waypoints must make a path (pathProblem() is empty).
  explicit ObstaclePath(const MovingObstacle& obstacle);

  // Position (m) and heading (rad, along the direction of travel) at `time` seconds.
  core::Pose2 poseAt(double time) const;
  // Length of one cycle (m): a loop's perimeter, or twice a back-and-forth path.
  double cycleLength() const { return arc_.back(); }

 private:
  std::vector<Eigen::Vector2d> points_;  // the cycle's corners, its first point again at the end
  std::vector<double> arc_;              // distance along the cycle to each corner
  double speed_;
  double start_time_;
  double offset_;
};

}  // namespace slamsim::sim
