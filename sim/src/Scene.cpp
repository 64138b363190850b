#include "sim/Scene.h"

#include <cmath>
#include <cstdio>
#include <utility>

#include "sim/ContactPruning.h"

namespace slamsim::sim {
namespace {

int requireId(const mjModel* m, mjtObj type, const std::string& name, const char* what,
              const RobotDescription& robot) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw SimError(robot.mjcf_path + ": no " + what + " named '" + name + "'");
  return id;
}

// The world, the robot and the obstacles' mocap bodies in one model.
MujocoModel composeModel(const std::string& world_xml, const RobotDescription& robot,
                         const PhysicsSettings& physics,
                         const std::vector<MovingObstacle>& obstacles) {
  // Each part compiles alone first: MuJoCo reports errors inside an <include> without the
  // file's name or line, so a broken world would otherwise read as a broken scene.
  MujocoModel::fromFile(world_xml);
  const std::string what = world_xml + " with " + robot.mjcf_path;
  const std::string bodies = movingObstaclesXml(obstacles);
  MujocoModel composed =
      MujocoModel::fromXmlString(composeSceneXml(world_xml, robot.mjcf_path, bodies), what);
  if (physics.prune_contact_pairs) {
    // A second compile with the exclusions the first one shows to be safe.
    const std::string exclusions = contactExclusionXml(neverTouchingBodyPairs(composed.model()));
    if (!exclusions.empty()) {
      composed = MujocoModel::fromXmlString(
          composeSceneXml(world_xml, robot.mjcf_path, bodies + exclusions), what);
    }
  }
  return composed;
}

}  // namespace

std::string composeSceneXml(const std::string& world_xml, const std::string& robot_xml,
                            const std::string& extra) {
  // Both parts are whole MJCF files; <include> merges their sections into one model.
  return "<mujoco model=\"slamsim_scene\">\n"
         "  <include file=\"" +
         world_xml +
         "\"/>\n"
         "  <include file=\"" +
         robot_xml + "\"/>\n" + extra + "</mujoco>\n";
}

Scene::Scene(MujocoModel mujoco, RobotDescription robot)
    : mujoco_(std::move(mujoco)), robot_(std::move(robot)) {}

Scene Scene::create(const std::string& world_xml, const RobotDescription& robot,
                    const core::Pose2& start, const PhysicsSettings& physics,
                    const std::vector<MovingObstacle>& obstacles) {
  Scene scene(composeModel(world_xml, robot, physics, obstacles), robot);
  for (const MovingObstacle& o : obstacles) {
    const int body = mj_name2id(scene.model(), mjOBJ_BODY, obstacleBodyName(o).c_str());
    scene.obstacles_.push_back({scene.model()->body_mocapid[body], ObstaclePath(o), o.z});
  }
  mjModel* m = scene.model();
  m->opt.timestep = physics.dt;
  m->opt.integrator = physics.implicit ? mjINT_IMPLICIT : mjINT_EULER;
  m->opt.iterations = physics.solver_iterations;
  m->opt.tolerance = physics.tolerance;
  m->opt.cone = physics.elliptic_cones ? mjCONE_ELLIPTIC : mjCONE_PYRAMIDAL;
  m->opt.jacobian = physics.jacobian == "dense"    ? mjJAC_DENSE
                    : physics.jacobian == "sparse" ? mjJAC_SPARSE
                                                   : mjJAC_AUTO;
  m->opt.solver = physics.solver == "pgs"  ? mjSOL_PGS
                  : physics.solver == "cg" ? mjSOL_CG
                                           : mjSOL_NEWTON;
  if (physics.floor_friction > 0.0) {
    for (int g = 0; g < m->ngeom; ++g) m->geom_friction[3 * g] = physics.floor_friction;
  }

  scene.base_body_ = requireId(m, mjOBJ_BODY, robot.base_body, "body", robot);
  const int free_joint = m->body_jntadr[scene.base_body_];
  if (free_joint < 0 || m->jnt_type[free_joint] != mjJNT_FREE) {
    throw SimError(robot.mjcf_path + ": base body '" + robot.base_body + "' needs a free joint");
  }
  for (int i = 0; i < 4; ++i) {
    const int joint = requireId(m, mjOBJ_JOINT, robot.wheel_joints[i], "joint", robot);
    scene.wheel_qpos_[i] = m->jnt_qposadr[joint];
    scene.wheel_dof_[i] = m->jnt_dofadr[joint];
    scene.wheel_actuator_[i] =
        requireId(m, mjOBJ_ACTUATOR, robot.wheel_actuators[i], "actuator", robot);
  }
  for (const auto& mount : robot.mounts) requireId(m, mjOBJ_SITE, mount.second, "site", robot);

  // The free joint's reference pose becomes the start pose, so every reset starts there.
  mjtNum* q = m->qpos0 + m->jnt_qposadr[free_joint];
  q[0] = start.x;
  q[1] = start.y;
  q[3] = std::cos(start.yaw / 2.0);
  q[4] = 0.0;
  q[5] = 0.0;
  q[6] = std::sin(start.yaw / 2.0);
  scene.mujoco_.reset();
  scene.placeObstacles(0.0);
  // Let the robot settle onto its rollers with the motors holding still, so t = 0 starts
  // from rest on the floor (an IMU then reads +g, not the free fall of the first contact).
  mjData* d = scene.data();
  const int settle_steps = static_cast<int>(std::lround(physics.settle_time / physics.dt));
  for (int i = 0; i < settle_steps; ++i) {
    for (int w = 0; w < 4; ++w) d->ctrl[scene.wheel_actuator_[w]] = 0.0;
    scene.step();
  }
  if (settle_steps > 0 && !scene.standsOnSomething()) {
    char where[64];
    std::snprintf(where, sizeof(where), "(%.2f, %.2f)", start.x, start.y);
    throw SimError(world_xml + ": nothing holds the robot up at the start pose " + where +
                   ": the world needs a floor there");
  }
  d->time = 0.0;
  return scene;
}

bool Scene::standsOnSomething() const {
  const mjModel* m = model();
  const mjData* d = data();
  for (int i = 0; i < d->ncon; ++i) {
    const bool robot1 = m->body_rootid[m->geom_bodyid[d->contact[i].geom1]] == base_body_;
    const bool robot2 = m->body_rootid[m->geom_bodyid[d->contact[i].geom2]] == base_body_;
    if (robot1 != robot2) return true;
  }
  return false;
}

void Scene::step() {
  mjData* d = data();
  mj_step(model(), d);
  if (d->warning[mjWARN_BADQACC].number > 0) {
    throw SimError("physics became unstable at t = " + std::to_string(d->time) +
                   " s (try a smaller physics.dt)");
  }
}

void Scene::placeObstacles(double time) {
  mjData* d = data();
  for (const PlacedObstacle& o : obstacles_) {
    const core::Pose2 pose = o.path.poseAt(time);
    mjtNum* p = d->mocap_pos + 3 * o.mocap;
    mjtNum* q = d->mocap_quat + 4 * o.mocap;
    p[0] = pose.x;
    p[1] = pose.y;
    p[2] = o.z;
    q[0] = std::cos(pose.yaw / 2.0);
    q[1] = 0.0;
    q[2] = 0.0;
    q[3] = std::sin(pose.yaw / 2.0);
  }
}

core::StampedPose3 Scene::basePose(double time) const {
  const mjData* d = data();
  core::StampedPose3 pose;
  pose.time = time;
  const mjtNum* p = d->xpos + 3 * base_body_;
  const mjtNum* q = d->xquat + 4 * base_body_;
  pose.position = Eigen::Vector3d(p[0], p[1], p[2]);
  pose.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
  return pose;
}

core::Pose2 Scene::basePose2() const {
  const mjData* d = data();
  const mjtNum* p = d->xpos + 3 * base_body_;
  const mjtNum* R = d->xmat + 9 * base_body_;
  // Heading of the body x axis projected on the floor; robust to small roll and pitch.
  return {p[0], p[1], std::atan2(R[3], R[0])};
}

int Scene::mountSite(const std::string& mount) const {
  const auto it = robot_.mounts.find(mount);
  if (it == robot_.mounts.end()) throw SimError("robot has no mount named '" + mount + "'");
  return mj_name2id(model(), mjOBJ_SITE, it->second.c_str());
}

}  // namespace slamsim::sim
