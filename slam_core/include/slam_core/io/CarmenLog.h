#pragma once

#include <string>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/messages/LidarScan.h"

namespace slamsim::core {

// Lines of the CARMEN log format (as in the Freiburg/Radish SLAM logs). Every line ends with
// `timestamp hostname logger_timestamp`; slamsim writes hostname "slamsim" and the simulated
// time as both timestamps.

// ODOM x y theta tv rv accel ...
std::string formatCarmenOdom(double time, const Pose2& odom, const Twist2& velocity);
// ROBOTLASER1 with the scan's own angles; a beam without a return is written as 0 (below any
// valid range). `laser` and `robot` are the odometry poses of the laser and the robot base.
std::string formatCarmenRobotLaser(const LidarScan& scan, const Pose2& laser, const Pose2& robot,
                                   const Twist2& velocity);
// TRUEPOS true_x true_y true_theta odom_x odom_y odom_theta ...
std::string formatCarmenTruePos(double time, const Pose2& truth, const Pose2& odom);

}  // namespace slamsim::core
