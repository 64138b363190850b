#pragma once

#include <Eigen/Geometry>

namespace slamsim::core {

// A rigid motion's tangent vector: translation part first, rotation (axis times angle) last.
using Twist3 = Eigen::Matrix<double, 6, 1>;

// SE(3)'s exponential and logarithm, so a motion can be scaled along its screw (constant
// velocity de-skew) and small corrections can be applied on the manifold (ICP updates).
Eigen::Isometry3d se3Exp(const Twist3& twist);
Twist3 se3Log(const Eigen::Isometry3d& motion);

}  // namespace slamsim::core
