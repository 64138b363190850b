#pragma once

#include <vector>

#include "slam_core/geometry/StampedPose3.h"

namespace slamsim::core {

// Errors of a 3D trajectory against the ground truth of the same instants, for odometry that
// climbs ramps and changes floors (lidar_odom_3d).
struct Trajectory3dErrors {
  size_t poses = 0;
  double ate_rmse = 0.0;          // m, in the shared start frame (no alignment)
  double ate_rmse_aligned = 0.0;  // m, after the best SE(3) alignment (Umeyama, no scale)
  double ate_max = 0.0;           // m, unaligned
  double distance = 0.0;          // m travelled along the ground truth
  double end_error = 0.0;         // m between the last estimate and the last true position
  // The total-station research's error rate: end-point error per distance travelled.
  double error_rate = 0.0;
  // Translation drift per 100 m (KITTI's measure): for every start pose, the error of the
  // relative pose to the first pose at least 100 m further along the truth, per metre of
  // that stretch, times 100, averaged. A path shorter than 100 m gives its whole length.
  double drift_per_100m = 0.0;  // m
};

// `estimate[i]` and `truth[i]` belong to the same instant; throws std::invalid_argument when
// the two differ in length or hold fewer than two poses.
Trajectory3dErrors evaluateTrajectory3d(const std::vector<StampedPose3>& estimate,
                                        const std::vector<StampedPose3>& truth);

}  // namespace slamsim::core
