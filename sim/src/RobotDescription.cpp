#include "sim/RobotDescription.h"

#include "config/ConfigNode.h"

namespace slamsim::sim {

RobotDescription RobotDescription::load(const std::string& yaml_path) {
  using config::ConfigNode;
  using config::Range;
  const ConfigNode root = ConfigNode::loadFile(yaml_path, {});
  RobotDescription robot;
  robot.name = root.requireString("name");
  const size_t slash = yaml_path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : yaml_path.substr(0, slash);
  robot.mjcf_path = dir + "/" + root.requireString("mjcf");
  robot.base_body = root.requireString("base_body");
  robot.wheel_radius = root.requireDouble("wheel_radius", Range::positive());
  robot.lx = root.requireDouble("lx", Range::positive());
  robot.ly = root.requireDouble("ly", Range::positive());
  robot.ticks_per_rev = static_cast<int>(root.requireInt("ticks_per_rev", Range::positive()));
  robot.max_wheel_speed = root.requireDouble("max_wheel_speed", Range::positive());

  const char* const kWheelOrder[4] = {"front_left", "front_right", "rear_left", "rear_right"};
  const std::vector<ConfigNode> wheels = root.requireSectionList("wheels");
  if (wheels.size() != 4) {
    root.fail("wheels", "expected four wheels: front_left, front_right, rear_left, rear_right");
  }
  for (size_t i = 0; i < 4; ++i) {
    wheels[i].requireString("name", {kWheelOrder[i]});
    robot.wheel_joints[i] = wheels[i].requireString("joint");
    robot.wheel_actuators[i] = wheels[i].requireString("actuator");
    wheels[i].done();
  }
  const ConfigNode mounts = root.requireChild("mounts");
  for (const std::string& key : mounts.keys()) robot.mounts[key] = mounts.requireString(key);
  mounts.done();
  root.done();
  return robot;
}

}  // namespace slamsim::sim
