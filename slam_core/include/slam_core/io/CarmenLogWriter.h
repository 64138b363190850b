#pragma once

#include <deque>
#include <functional>
#include <optional>
#include <string>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/messages/LidarScan.h"

namespace slamsim::core {

// Writes a CARMEN log as its consumers (CARMEN's tools, OpenSLAM GMapping's reader) expect it:
//   - PARAM robot_frontlaser_offset / _side_offset / _angular_offset first (the laser mount);
//   - lines in time order in the file: a scan, stamped at its first beam but complete only at
//     its last, is written before the ODOM lines that followed that stamp (they are held back
//     for at most `max_scan_duration`);
//   - each scan's odometry pose interpolated to the scan's stamp between the ODOM readings
//     around it (not the nearest reading), the laser pose being that pose with the mount;
//   - a beam without a return as the scan's max range, the convention of the reference logs.
// `sink` receives each line (newline included) in file order. Without a laser (a log of
// odometry only) pass max_scan_duration 0 and no mount.
class CarmenLogWriter {
 public:
  CarmenLogWriter(std::function<void(const std::string&)> sink, double max_scan_duration,
                  const std::optional<Pose2>& laser_in_base);

  void odometry(double time, const Pose2& pose, const Twist2& velocity);
  // The scan with the laser's mount on the base and the true base pose at the scan's stamp
  // (written as TRUEPOS).
  void laser(const LidarScan& scan, const Pose2& laser_in_base, const Pose2& truth);
  // Writes every held line.
  void flush();

 private:
  struct Odometry {
    double time = 0.0;
    Pose2 pose;
    Twist2 velocity;
  };
  // The odometry at `time`: linear between the readings around it, else the nearest one.
  Odometry odometryAt(double time) const;
  void write(const Odometry& o);
  void writeHeldUpTo(double time);

  std::function<void(const std::string&)> sink_;
  double max_scan_duration_;
  std::deque<Odometry> held_;             // ODOM readings not yet written, in time order
  std::optional<Odometry> last_written_;  // for interpolating at a stamp before the held ones
};

// Line formats (CARMEN; the Freiburg/Radish logs). Every line ends with `timestamp hostname
// logger_timestamp`; slamsim writes hostname "slamsim" and the simulated time as both.
// ODOM x y theta tv rv accel ...
std::string formatCarmenOdom(double time, const Pose2& odom, const Twist2& velocity);
// ROBOTLASER1 laser_type start_angle fov resolution max_range accuracy remission_mode n r1..rn
// 0 laser_pose robot_pose tv rv forward_safety side_safety turn_axis ...; fov = (n - 1) *
// resolution as CARMEN computes it; a beam without a return is written as max_range.
std::string formatCarmenRobotLaser(const LidarScan& scan, const Pose2& laser, const Pose2& robot,
                                   const Twist2& velocity);
// TRUEPOS true_x true_y true_theta odom_x odom_y odom_theta ...
std::string formatCarmenTruePos(double time, const Pose2& truth, const Pose2& odom);

}  // namespace slamsim::core
