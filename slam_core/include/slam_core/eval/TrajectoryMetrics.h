#pragma once

#include <vector>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/mapping/OccupancyRaster.h"

namespace slamsim::core {

// An estimated pose and the ground truth at the same instant.
struct PosePair {
  double time = 0.0;
  Pose2 estimate;
  Pose2 truth;
};

struct TrajectoryErrors {
  size_t poses = 0;
  double ate_rmse = 0.0;          // m, in the shared start frame (no alignment)
  double ate_rmse_aligned = 0.0;  // m, after the best SE(2) alignment (Umeyama, no scale)
  double ate_max = 0.0;           // m, unaligned
  // The unaligned error split along the world axes, and the heading error: a scan matcher
  // degenerate along a corridor shows it on one axis only.
  double ate_x_rmse = 0.0;     // m
  double ate_y_rmse = 0.0;     // m
  double yaw_rmse = 0.0;       // rad
  double rpe_per_m = 0.0;      // m of translation error per m travelled, over 1 m segments
  double rpe_per_s = 0.0;      // m of translation error per 1 s step (RMSE)
  double rpe_rot_per_s = 0.0;  // rad per 1 s step (RMSE)
};

// ATE and RPE (Sturm et al. 2012, in 2D) over time-ordered pairs.
TrajectoryErrors evaluateTrajectory(const std::vector<PosePair>& pairs);

struct MapAgreement {
  size_t estimated_occupied = 0;
  size_t true_occupied = 0;
  double precision = 0.0;  // estimated occupied cells within one cell of a true occupied cell
  double recall = 0.0;     // true occupied cells within one cell of an estimated one (seen ones)
  double iou = 0.0;        // |E ∩ T| / |E ∪ T| with the same one-cell tolerance
};

// Compares an estimated occupancy map with the ground-truth floor plan on the floor plan's
// cells. Recall counts only wall surfaces the robot observed: true occupied cells next to true
// free space with estimated free space within two cells (the inside of a wall, or a wall
// never in sight, cannot be mapped).
MapAgreement compareMaps(const OccupancyRaster& estimate, const OccupancyRaster& truth);

}  // namespace slamsim::core
