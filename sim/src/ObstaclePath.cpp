#include "sim/ObstaclePath.h"

#include <algorithm>
#include <cmath>

namespace slamsim::sim {

ObstaclePath::ObstaclePath(const MovingObstacle& obstacle)
    : speed_(obstacle.speed), start_time_(obstacle.start_time), offset_(obstacle.offset) {
  for (const auto& w : obstacle.waypoints) points_.emplace_back(w[0], w[1]);
  if (obstacle.mode == PathMode::kLoop) {
    points_.push_back(points_.front());
  } else {
    for (size_t i = obstacle.waypoints.size() - 1; i-- > 0;) points_.push_back(points_[i]);
  }
  arc_.push_back(0.0);
  for (size_t i = 1; i < points_.size(); ++i) {
    arc_.push_back(arc_.back() + (points_[i] - points_[i - 1]).norm());
  }
}

core::Pose2 ObstaclePath::poseAt(double time) const {
  const double walked = speed_ * std::max(0.0, time - start_time_);
  // fmod is exact, so the place in the cycle does not drift over a long run.
  const double s = std::fmod(offset_ + walked, cycleLength());
  const size_t last_segment = points_.size() - 2;
  const size_t i = std::min<size_t>(
      last_segment,
      static_cast<size_t>(std::upper_bound(arc_.begin(), arc_.end(), s) - arc_.begin() - 1));
  const Eigen::Vector2d along = points_[i + 1] - points_[i];
  const double fraction = (s - arc_[i]) / (arc_[i + 1] - arc_[i]);
  const Eigen::Vector2d p = points_[i] + fraction * along;
  return {p.x(), p.y(), std::atan2(along.y(), along.x())};
}

}  // namespace slamsim::sim
