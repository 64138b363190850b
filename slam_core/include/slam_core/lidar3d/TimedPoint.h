#pragma once

#include <Eigen/Core>

namespace slamsim::core {

// A point and the instant it was measured at (s, from any reference), so a thinned scan can
// still be de-skewed again: a voxel's centroid keeps the mean instant of its points.
struct TimedPoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double time = 0.0;
};

}  // namespace slamsim::core
