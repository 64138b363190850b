#include "sim/RobotDescription.h"

#include <Eigen/Core>
#include <algorithm>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>

#include "config/ConfigNode.h"
#include "sim/MujocoModel.h"
#include "sim/ResourceLocator.h"

namespace slamsim::sim {
namespace {

using config::ConfigNode;
using config::Range;

// Half extents, in the geom's own frame, of the box that holds the geom.
Eigen::Vector3d geomHalfExtents(const mjModel* m, int geom) {
  const mjtNum* s = m->geom_size + 3 * geom;
  switch (m->geom_type[geom]) {
    case mjGEOM_BOX:
    case mjGEOM_ELLIPSOID:
      return {s[0], s[1], s[2]};
    case mjGEOM_SPHERE:
      return Eigen::Vector3d::Constant(s[0]);
    case mjGEOM_CYLINDER:
      return {s[0], s[0], s[1]};
    case mjGEOM_CAPSULE:
      return {s[0], s[0], s[1] + s[0]};
    default:  // meshes and anything else: the bounding sphere
      return Eigen::Vector3d::Constant(m->geom_rbound[geom]);
  }
}

// Footprint of the geoms that can touch something (contype or conaffinity set), with the
// model at its reference pose; visual-only geoms do not count.
RobotFootprint measureFootprint(const MujocoModel& robot, int base_body) {
  using RowMajor3 = Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>;
  const mjModel* m = robot.model();
  const mjData* d = robot.data();
  const Eigen::Vector3d base_pos(d->xpos + 3 * base_body);
  const RowMajor3 base_rot = Eigen::Map<const RowMajor3>(d->xmat + 9 * base_body);
  RobotFootprint f{
      std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->body_rootid[m->geom_bodyid[g]] != base_body) continue;
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;
    const Eigen::Matrix3d in_base =
        base_rot.transpose() * Eigen::Map<const RowMajor3>(d->geom_xmat + 9 * g);
    const Eigen::Vector3d center =
        base_rot.transpose() * (Eigen::Vector3d(d->geom_xpos + 3 * g) - base_pos);
    const Eigen::Vector3d extent = in_base.cwiseAbs() * geomHalfExtents(m, g);
    f.min_x = std::min(f.min_x, center.x() - extent.x());
    f.max_x = std::max(f.max_x, center.x() + extent.x());
    f.min_y = std::min(f.min_y, center.y() - extent.y());
    f.max_y = std::max(f.max_y, center.y() + extent.y());
  }
  if (f.min_x > f.max_x) return {};  // no colliding geom: a point robot
  return f;
}

// The names robot.yaml gives must exist in the MJCF, with the roles slamsim relies on.
void checkAgainstModel(const ConfigNode& root, const std::vector<ConfigNode>& wheels,
                       const ConfigNode& mounts, RobotDescription& robot) {
  const MujocoModel model = MujocoModel::fromFile(robot.mjcf_path);
  const mjModel* m = model.model();
  const std::string& mjcf = robot.mjcf_path;
  const int base = mj_name2id(m, mjOBJ_BODY, robot.base_body.c_str());
  if (base < 0) root.fail("base_body", "no body '" + robot.base_body + "' in " + mjcf);
  const int free_joint = m->body_jntadr[base];
  if (m->body_parentid[base] != 0 || free_joint < 0 || m->jnt_type[free_joint] != mjJNT_FREE) {
    root.fail("base_body", "body '" + robot.base_body + "' in " + mjcf +
                               " must be a child of the world body with a free joint");
  }
  for (size_t i = 0; i < 4; ++i) {
    const int joint = mj_name2id(m, mjOBJ_JOINT, robot.wheel_joints[i].c_str());
    if (joint < 0) wheels[i].fail("joint", "no joint '" + robot.wheel_joints[i] + "' in " + mjcf);
    if (m->jnt_type[joint] != mjJNT_HINGE) {
      wheels[i].fail("joint",
                     "joint '" + robot.wheel_joints[i] + "' in " + mjcf + " is not a hinge");
    }
    const int actuator = mj_name2id(m, mjOBJ_ACTUATOR, robot.wheel_actuators[i].c_str());
    if (actuator < 0) {
      wheels[i].fail("actuator", "no actuator '" + robot.wheel_actuators[i] + "' in " + mjcf);
    }
    if (m->actuator_trntype[actuator] != mjTRN_JOINT || m->actuator_trnid[2 * actuator] != joint) {
      wheels[i].fail("actuator", "actuator '" + robot.wheel_actuators[i] + "' in " + mjcf +
                                     " does not drive joint '" + robot.wheel_joints[i] + "'");
    }
  }
  for (const auto& [mount, site] : robot.mounts) {
    if (mj_name2id(m, mjOBJ_SITE, site.c_str()) < 0) {
      mounts.fail(mount, "no site '" + site + "' in " + mjcf);
    }
  }
  robot.footprint = measureFootprint(model, base);
}

// The file's bytes, or empty when it cannot be read (the loader then reports it).
std::string contentsOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return in ? text.str() : std::string();
}

// A robot loaded before, with the contents of the two files it came from.
struct LoadedRobot {
  std::string yaml;
  std::string mjcf;
  RobotDescription robot;
};

RobotDescription loadAndCheck(const std::string& yaml_path) {
  const ConfigNode root = ConfigNode::loadFile(yaml_path, {});
  RobotDescription robot;
  robot.name = root.requireString("name");
  const size_t slash = yaml_path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : yaml_path.substr(0, slash);
  const std::string mjcf = root.requireString("mjcf");
  robot.mjcf_path = dir + "/" + mjcf;
  if (mjcf.empty() || !fileExists(robot.mjcf_path)) {
    root.fail("mjcf", "no file '" + robot.mjcf_path + "'");
  }
  robot.base_body = root.requireString("base_body");
  // Upper bounds well beyond any wheeled indoor robot: a value past them is a unit mistake
  // (mm for m, deg for rad), and an encoder count must fit the int it is kept in.
  robot.wheel_radius = root.requireDouble("wheel_radius", {0.0, 1.0, true, false});
  robot.lx = root.requireDouble("lx", {0.0, 5.0, true, false});
  robot.ly = root.requireDouble("ly", {0.0, 5.0, true, false});
  robot.ticks_per_rev = static_cast<int>(root.requireInt("ticks_per_rev", {1.0, 1.0e8}));
  robot.max_wheel_speed = root.requireDouble("max_wheel_speed", {0.0, 1000.0, true, false});

  const char* const kWheelOrder[4] = {"front_left", "front_right", "rear_left", "rear_right"};
  const std::vector<ConfigNode> wheels = root.requireSectionList("wheels");
  if (wheels.size() != 4) {
    root.fail("wheels",
              "expected four wheels (front_left, front_right, rear_left, rear_right), got " +
                  std::to_string(wheels.size()));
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
  checkAgainstModel(root, wheels, mounts, robot);
  return robot;
}

}  // namespace

// Checking against the MJCF compiles it into a model and data, which costs far more than the
// rest of a scenario's validation (about 65 ms under AddressSanitizer, mostly zero-filling
// MuJoCo's arena). A process that loads the same robot again (the scenario loader before
// each run, a sweep, the fuzzer) reuses the result while both files hold the same bytes.
RobotDescription RobotDescription::load(const std::string& yaml_path) {
  static std::mutex mutex;
  static std::map<std::string, LoadedRobot> loaded;
  const std::string yaml = contentsOf(yaml_path);
  {
    const std::lock_guard<std::mutex> lock(mutex);
    const auto it = loaded.find(yaml_path);
    if (it != loaded.end() && !yaml.empty() && it->second.yaml == yaml &&
        it->second.mjcf == contentsOf(it->second.robot.mjcf_path)) {
      return it->second.robot;
    }
  }
  RobotDescription robot = loadAndCheck(yaml_path);
  const std::lock_guard<std::mutex> lock(mutex);
  loaded[yaml_path] = {yaml, contentsOf(robot.mjcf_path), robot};
  return robot;
}

}  // namespace slamsim::sim
