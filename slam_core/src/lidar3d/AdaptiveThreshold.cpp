#include "slam_core/lidar3d/AdaptiveThreshold.h"

#include <cmath>

namespace slamsim::core {

AdaptiveThreshold::AdaptiveThreshold(double initial_threshold, double min_motion, double max_range)
    : initial_(initial_threshold), min_motion_(min_motion), max_range_(max_range) {}

void AdaptiveThreshold::addCorrection(const Eigen::Isometry3d& correction) {
  const double angle = Eigen::AngleAxisd(correction.rotation()).angle();
  const double error = correction.translation().norm() + 2.0 * max_range_ * std::sin(0.5 * angle);
  if (error <= min_motion_) return;
  sum_squares_ += error * error;
  ++samples_;
}

double AdaptiveThreshold::sigma() const {
  if (samples_ == 0) return initial_;
  return std::sqrt(sum_squares_ / static_cast<double>(samples_));
}

}  // namespace slamsim::core
