#pragma once

#include <Eigen/Core>

#include "slam_core/geometry/Pose2.h"

namespace slamsim::core {

// Extended Kalman filter on a planar pose (x, y, yaw), loosely coupled: motion increments in
// the body frame drive the prediction, full-pose measurements (a scan match) correct it.
class PoseEkf2d {
 public:
  PoseEkf2d(const Pose2& initial, const Eigen::Matrix3d& covariance);

  // x <- x (+) delta, with delta's covariance in the body frame.
  void predict(const Pose2& delta, const Eigen::Matrix3d& delta_covariance);
  // Fuses a measured pose with covariance R; the yaw innovation is wrapped. Returns false and
  // leaves the state alone when the Mahalanobis distance exceeds `gate` (chi-square, 3 dof).
  bool update(const Pose2& measured, const Eigen::Matrix3d& R, double gate = 1e9);

  const Pose2& pose() const { return pose_; }
  const Eigen::Matrix3d& covariance() const { return P_; }

 private:
  Pose2 pose_;
  Eigen::Matrix3d P_;
};

}  // namespace slamsim::core
