#pragma once

#include <Eigen/Core>
#include <vector>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/scan_matching/LocalMap2d.h"

namespace slamsim::core {

struct IcpSettings {
  int max_iterations = 30;
  double max_correspondence = 0.5;   // m, first iteration
  double min_correspondence = 0.15;  // m, reached linearly by the last third of the iterations
  double huber = 0.03;               // m, robust loss scale (scans carry clutter and dynamics)
  double convergence = 1e-5;         // stop when the update is below this (m and rad)
  int min_matches = 25;              // fewer correspondences: the match is not trusted
};

struct IcpResult {
  Pose2 pose;  // sensor pose in the map frame
  int matches = 0;
  int iterations = 0;
  double rms = 0.0;  // m, robust residual of the last iteration
  bool ok = false;   // enough matches
  // Covariance of (x, y, yaw) from the Gauss-Newton Hessian, sigma^2 H^-1 (Censi 2007's
  // first-order estimate): large along directions the scene does not constrain, such as the
  // axis of a featureless corridor.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
};

// A Gaussian prior on the sensor pose: the wheels' word where the scene says little (the axis
// of a featureless corridor). `information` is in the units of the point residuals' sum, i.e.
// the prior's inverse covariance times the points' variance.
struct IcpPrior {
  Pose2 pose;  // sensor pose in the map frame
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
};

// Point-to-line ICP (Censi 2008 style, Gauss-Newton with a Huber loss): each scan point (sensor
// frame) is paired with its nearest map point, and the residual is the distance along that
// point's normal (point-to-point where the map is clutter without a line-like normal; map points
// on a sparsely sampled surface, LocalMap2d::sparseSurface, pair with nothing). Starts from
// `guess` (the sensor pose predicted by odometry).
// With `prior`, its term joins every Gauss-Newton step.
IcpResult matchPointToLine(const std::vector<Eigen::Vector2d>& scan_points, const LocalMap2d& map,
                           const Pose2& guess, const IcpSettings& settings = {},
                           const IcpPrior* prior = nullptr);

}  // namespace slamsim::core
