#pragma once

#include <Eigen/Geometry>

namespace slamsim::core {

// A timestamped 3D pose, the unit of a TUM trajectory line.
struct StampedPose3 {
  double time = 0.0;  // seconds
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

}  // namespace slamsim::core
