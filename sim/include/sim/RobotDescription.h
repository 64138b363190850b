#pragma once

#include <array>
#include <map>
#include <string>

#include "slam_core/odometry/MecanumKinematics.h"
#include "slam_core/odometry/OdometryModel.h"

namespace slamsim::sim {

// The rectangle, in the base frame (x forward, y left), that holds every colliding geom of the
// robot: what must be clear of obstacles where the robot starts.
struct RobotFootprint {
  double min_x = 0.0;
  double max_x = 0.0;
  double min_y = 0.0;
  double max_y = 0.0;
};

// What robot.yaml says about a robot: where its MJCF is, its kinematics and its mounts.
struct RobotDescription {
  std::string name;
  std::string mjcf_path;  // absolute
  std::string base_body;
  double wheel_radius = 0.0;
  double lx = 0.0;
  double ly = 0.0;
  int ticks_per_rev = 0;
  double max_wheel_speed = 0.0;
  std::array<std::string, 4> wheel_joints;     // slamsim wheel order (fl, fr, rl, rr)
  std::array<std::string, 4> wheel_actuators;  // same order
  std::map<std::string, std::string> mounts;   // mount name -> site name
  RobotFootprint footprint;                    // measured from the MJCF

  core::MecanumKinematics kinematics() const { return {wheel_radius, lx, ly}; }
  // How the base moves, for the SLAM pipelines' odometry model: robot.yaml describes four
  // Mecanum wheels (kinematics()), so every robot is a Mecanum base.
  core::DriveKind drive() const { return core::DriveKind::kMecanum; }

  // Reads and validates robots/<name>/robot.yaml, and checks it against its MJCF: the file
  // compiles, and the base body, wheel joints, actuators and mount sites it names exist. Throws
  // config::ConfigError naming robot.yaml's line, or SimError naming the MJCF's.
  static RobotDescription load(const std::string& yaml_path);
};

}  // namespace slamsim::sim
