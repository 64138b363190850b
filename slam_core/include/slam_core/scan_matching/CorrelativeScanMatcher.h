#pragma once

#include <Eigen/Core>
#include <vector>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/scan_matching/LocalMap2d.h"

namespace slamsim::core {

struct CorrelativeSettings {
  double resolution = 0.05;     // m, likelihood grid and translation step
  double sigma = 0.05;          // m, Gaussian width of a map point's likelihood
  double linear_window = 0.3;   // m, search half-width in x and y around the guess
  double angular_window = 0.2;  // rad, search half-width in yaw
  double angular_step = 0.01;   // rad
};

// Exhaustive correlative scan matching (Olson 2009, single resolution): every pose of a
// window around the guess is scored by the summed likelihood of the scan points on a grid
// blurred from the map; the best one wins. Robust to poor guesses, quantised to the steps,
// so it is followed by ICP refinement in the `correlative` matcher of lidar_odom.
class CorrelativeScanMatcher {
 public:
  explicit CorrelativeScanMatcher(const CorrelativeSettings& settings = {});

  // Rebuilds the likelihood grid from the map's points (call when the map changed).
  void setMap(const LocalMap2d& map);
  // Best sensor pose in the window around `guess`; `score` is the mean point likelihood.
  Pose2 match(const std::vector<Eigen::Vector2d>& scan_points, const Pose2& guess,
              double* score = nullptr) const;

 private:
  double likelihood(double x, double y) const;

  CorrelativeSettings settings_;
  double origin_x_ = 0.0, origin_y_ = 0.0;
  int width_ = 0, height_ = 0;
  std::vector<float> grid_;
};

}  // namespace slamsim::core
