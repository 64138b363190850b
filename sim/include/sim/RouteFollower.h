#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "config/ConfigNode.h"
#include "slam_core/geometry/Pose2.h"

namespace slamsim::sim {

enum class HeadingMode {
  kFixed,      // keep the start heading (or `fixed_yaw`) the whole way: a holonomic strafe
  kAlongPath,  // face along the path, turning at corners
};

// A waypoint where the robot comes to rest and waits, as a survey route stops at checkpoints.
struct RouteCheckpoint {
  int waypoint = 0;    // index into RouteSpec::waypoints; on every lap
  double dwell = 3.0;  // s at rest

  // The waypoint's range depends on the route's waypoints, so the route's reader checks it.
  template <class Fields>
  void fields(Fields& f) {
    f.required("waypoint", waypoint);
    f("dwell", dwell, config::Range{0.0, 3600.0, true, false});
  }
};

struct RouteSpec {
  std::vector<Eigen::Vector2d> waypoints;
  std::vector<RouteCheckpoint> checkpoints;
  bool closed = true;            // return to the start position after the last waypoint
  int laps = 1;                  // times the (closed) circuit is driven
  double speed = 0.4;            // m/s, cruise speed
  double acceleration = 0.5;     // m/s^2, limit on the change of the velocity vector
  double yaw_rate = 1.0;         // rad/s
  double lookahead = 0.25;       // m, pursuit point ahead of the robot's projection on the path
  double goal_tolerance = 0.01;  // m
  HeadingMode heading = HeadingMode::kAlongPath;
  std::optional<double> fixed_yaw;  // rad, held with kFixed; the start yaw when not set
};

// Holonomic pure pursuit along a polyline that starts at the robot's start position. Each
// update projects the pose on the path (progress only moves forward), aims at the point one
// lookahead further, limits speed so the robot can stop at the goal and slow into sharp
// corners, and limits acceleration. Near the goal it servos onto the last point. A checkpoint
// is approached like the goal; the robot then stands still for its dwell time (counted while
// it is at rest) and goes on.
class RouteFollower {
 public:
  RouteFollower(const RouteSpec& spec, const core::Pose2& start);

  // Body twist for the next control period of length dt.
  core::Twist2 update(const core::Pose2& pose, double dt);

  bool finished() const { return finished_; }
  // Whether the robot is standing at a checkpoint now.
  bool dwelling() const { return dwell_left_ > 0.0; }
  const std::vector<Eigen::Vector2d>& path() const { return path_; }
  const Eigen::Vector2d& goal() const { return path_.back(); }
  double length() const { return arc_.back(); }

 private:
  Eigen::Vector2d pointAt(double s) const;
  size_t segmentAt(double s) const;
  double project(const Eigen::Vector2d& p);
  double cornerSpeedLimit(double s) const;
  // The arc position the robot must next come to rest at: a checkpoint or the goal.
  double nextStop() const;

  RouteSpec spec_;
  std::vector<Eigen::Vector2d> path_;
  std::vector<double> arc_;  // cumulative length at each path vertex
  size_t segment_ = 0;       // segment of the last projection
  double progress_ = 0.0;
  double hold_yaw_ = 0.0;
  Eigen::Vector2d velocity_ = Eigen::Vector2d::Zero();  // commanded, world frame
  double yaw_rate_ = 0.0;
  bool finished_ = false;
  std::vector<double> stops_;  // arc positions of checkpoints, ascending
  size_t stops_done_ = 0;
  double dwell_left_ = 0.0;  // s still to stand at the current checkpoint
  core::Pose2 dwell_pose_;   // pose at the last update while dwelling
  std::vector<double> stop_dwell_;
};

}  // namespace slamsim::sim
