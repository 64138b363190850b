#include "slam_core/rbpf/ParticleConvergence.h"

#include <cmath>

namespace slamsim::core {

Pose2 weightedMeanPose(const std::vector<Pose2>& poses,
                       const std::vector<double>& normalised_weights) {
  double mx = 0.0, my = 0.0, sin_sum = 0.0, cos_sum = 0.0;
  for (size_t i = 0; i < poses.size(); ++i) {
    const double w = normalised_weights[i];
    mx += w * poses[i].x;
    my += w * poses[i].y;
    sin_sum += w * std::sin(poses[i].yaw);
    cos_sum += w * std::cos(poses[i].yaw);
  }
  return {mx, my, std::atan2(sin_sum, cos_sum)};
}

ParticleSpread weightedSpread(const std::vector<Pose2>& poses,
                              const std::vector<double>& normalised_weights) {
  const Pose2 mean = weightedMeanPose(poses, normalised_weights);
  double position = 0.0, heading = 0.0;
  for (size_t i = 0; i < poses.size(); ++i) {
    const double w = normalised_weights[i];
    const double dx = poses[i].x - mean.x, dy = poses[i].y - mean.y;
    const double dyaw = normalizeAngle(poses[i].yaw - mean.yaw);
    position += w * (dx * dx + dy * dy);
    heading += w * dyaw * dyaw;
  }
  return {std::sqrt(position), std::sqrt(heading)};
}

void ConvergenceDetector::add(double time, const ParticleSpread& spread) {
  if (converged_at_) return;
  const bool below = spread.position <= position_threshold_ && spread.heading <= heading_threshold_;
  if (!below) {
    below_since_.reset();
    return;
  }
  if (!below_since_) below_since_ = time;
  if (time - *below_since_ >= hold_) converged_at_ = below_since_;
}

}  // namespace slamsim::core
