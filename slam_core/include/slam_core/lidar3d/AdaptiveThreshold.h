#pragma once

#include <Eigen/Geometry>

namespace slamsim::core {

// KISS-ICP's correspondence threshold: the spread of how far each registration moved a scan
// away from its constant-velocity prediction, measured as the largest displacement the
// correction causes to a point at `max_range` (translation plus 2 r sin(angle / 2)). ICP then
// pairs points within three such sigmas. Corrections below `min_motion` are not counted, so
// a robot standing still does not shrink the threshold to nothing.
class AdaptiveThreshold {
 public:
  AdaptiveThreshold(double initial_threshold, double min_motion, double max_range);

  // The correction of one registration: prediction⁻¹ · estimate.
  void addCorrection(const Eigen::Isometry3d& correction);
  // Sigma of the corrections so far; the initial threshold before there is any.
  double sigma() const;

 private:
  double initial_;
  double min_motion_;
  double max_range_;
  double sum_squares_ = 0.0;
  long samples_ = 0;
};

}  // namespace slamsim::core
