#pragma once

#include <optional>
#include <vector>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/geometry/StampedPose3.h"

namespace slamsim::core {

// The pose at `time` on a time-ordered trajectory: linear in position, shortest-arc in
// rotation (yaw for SE(2), slerp for SE(3)). Outside the trajectory's span: nullopt (no
// extrapolation; evaluation then skips the sample).
std::optional<StampedPose3> interpolate(const std::vector<StampedPose3>& trajectory, double time);
Pose2 interpolate(const Pose2& a, const Pose2& b, double fraction);

// Planar pose (x, y, yaw about z) of a 3D pose, and back (z = 0 unless given).
Pose2 toPose2(const StampedPose3& pose);
StampedPose3 toPose3(const Pose2& pose, double time, double z = 0.0);

}  // namespace slamsim::core
