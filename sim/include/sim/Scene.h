#pragma once

#include <array>
#include <string>
#include <vector>

#include "config/ConfigFields.h"
#include "sim/MovingObstacle.h"
#include "sim/MujocoModel.h"
#include "sim/ObstaclePath.h"
#include "sim/RobotDescription.h"
#include "slam_core/geometry/Pose2.h"
#include "slam_core/geometry/StampedPose3.h"

namespace slamsim::sim {

struct PhysicsSettings {
  double dt = 0.002;      // s; see docs/PERFORMANCE.md for why 2 ms
  bool implicit = false;  // MuJoCo's implicit-in-velocity integrator (4x slower here)
  int solver_iterations = 50;
  std::string solver = "newton";  // newton | cg | pgs
  double tolerance = 1e-8;        // solver early-exit tolerance
  bool elliptic_cones = false;    // friction cones: pyramidal (MuJoCo's default) or elliptic
  double settle_time = 0.5;       // s of physics before t = 0, motors holding still
  // Sliding friction of every contact (the rollers on the floor), replacing the models' own
  // (1.0); 0 keeps them. MuJoCo takes the larger of two geoms' coefficients, so every geom
  // gets it: lower values let the wheels slip.
  double floor_friction = 0.0;
  // Exclude body pairs whose geoms can never touch (ContactPruning.h): the same contacts,
  // found faster.
  bool prune_contact_pairs = true;
  // Constraint Jacobian: MuJoCo's "auto" takes dense below 60 DoFs, but the robot's 46 DoFs
  // are a shallow tree (36 rollers on 4 hubs) whose Jacobian is mostly zeros.
  std::string jacobian = "sparse";  // sparse | dense | auto

  // The keys of a scenario's `physics:` section, in run.json's order. settle_time is not one.
  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    f("dt", dt, Range{0.0, 0.01, true, false});
    f.choice("integrator", implicit, {{"euler", false}, {"implicit", true}});
    f("solver_iterations", solver_iterations, Range::closed(1, 1000));
    f("solver", solver, std::vector<std::string>{"newton", "cg", "pgs"});
    f("tolerance", tolerance, Range{0.0, 1e-2, true, false});
    f.choice("cone", elliptic_cones, {{"pyramidal", false}, {"elliptic", true}});
    f("prune_contact_pairs", prune_contact_pairs);
    f("jacobian", jacobian, std::vector<std::string>{"sparse", "dense", "auto"});
    // Only when set, so scenarios that keep the models' friction echo (and hash) as before.
    f.echoedWhenSet("floor_friction", floor_friction, 0.0, Range::closed(0.0, 10.0));
  }
};

// Geom group of every robot geom, so sensors' ray casts can leave the robot out.
constexpr int kRobotGeomGroup = 3;

// One world and one robot composed into a single MuJoCo model, the robot standing at its
// start pose, with the moving obstacles (people, carts) as mocap bodies. Owns the model; knows
// the robot's joints, actuators and mount sites by index.
class Scene {
 public:
  // Throws SimError naming the file: a world that does not compile or holds a NaN, a robot
  // that does not fit the world (clashing names), or, once settled, a robot that nothing holds
  // up (no floor under the start pose). The obstacles stand at their t = 0 poses meanwhile.
  static Scene create(const std::string& world_xml, const RobotDescription& robot,
                      const core::Pose2& start, const PhysicsSettings& physics,
                      const std::vector<MovingObstacle>& obstacles = {});

  mjModel* model() const { return mujoco_.model(); }
  mjData* data() const { return mujoco_.data(); }
  const RobotDescription& robot() const { return robot_; }

  // One physics step; throws SimError when MuJoCo reports the state went unstable.
  void step();
  // Puts every moving obstacle where its path has it at `time`. Called before the step whose
  // state the sensors see at `time`: mj_step's kinematics then place the obstacles' geoms
  // there, for every ray caster and camera alike.
  void placeObstacles(double time);
  size_t obstacleCount() const { return obstacles_.size(); }

  // Ground truth: the robot's base frame in the world, as MuJoCo computed it last step.
  core::StampedPose3 basePose(double time) const;
  core::Pose2 basePose2() const;

  int wheelQposAddress(int wheel) const { return wheel_qpos_[wheel]; }
  int wheelDofAddress(int wheel) const { return wheel_dof_[wheel]; }
  int wheelActuator(int wheel) const { return wheel_actuator_[wheel]; }
  int baseBody() const { return base_body_; }
  // Site id of a mount named in robot.yaml (lidar, imu, camera, prism); throws if unknown.
  int mountSite(const std::string& mount) const;

 private:
  Scene(MujocoModel mujoco, RobotDescription robot);
  // Whether a robot geom touches a world geom (after settling: something carries it).
  bool standsOnSomething() const;

  MujocoModel mujoco_;
  RobotDescription robot_;
  struct PlacedObstacle {
    int mocap = -1;  // index into mjData's mocap_pos and mocap_quat
    ObstaclePath path;
    double z = 0.0;
  };

  int base_body_ = -1;
  std::array<int, 4> wheel_qpos_{};
  std::array<int, 4> wheel_dof_{};
  std::array<int, 4> wheel_actuator_{};
  std::vector<PlacedObstacle> obstacles_;
};

// MJCF text that includes the world and the robot files into one model, followed by `extra`
// (MJCF sections: the obstacles' bodies, contact exclusions).
std::string composeSceneXml(const std::string& world_xml, const std::string& robot_xml,
                            const std::string& extra = "");

}  // namespace slamsim::sim
