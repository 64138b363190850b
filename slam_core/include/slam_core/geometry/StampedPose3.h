#pragma once

#include <Eigen/Geometry>

namespace slamsim::core {

// A timestamped 3D pose, the unit of a TUM trajectory line.
struct StampedPose3 {
  double time = 0.0;  // seconds
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

// The pose as a rigid transform (frame -> parent), as given: the orientation is not
// normalised again.
inline Eigen::Isometry3d toIsometry(const StampedPose3& pose) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = pose.orientation.toRotationMatrix();
  out.translation() = pose.position;
  return out;
}

}  // namespace slamsim::core
