#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "sim/Scene.h"
#include "slam_core/geometry/Pose2.h"

namespace slamsim::sensors {

// World pose of a MuJoCo site as MuJoCo computed it at the last step.
struct SiteFrame {
  Eigen::Vector3d position;
  Eigen::Matrix3d rotation;  // site frame -> world

  static SiteFrame of(const mjData* d, int site) {
    SiteFrame f;
    f.position = Eigen::Vector3d(d->site_xpos[3 * site], d->site_xpos[3 * site + 1],
                                 d->site_xpos[3 * site + 2]);
    f.rotation =
        Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * site);
    return f;
  }
};

// A mount site's planar pose in the robot base's frame (a laser's mount for SLAM and CARMEN).
inline core::Pose2 mountInBase(const sim::Scene& scene, const std::string& mount) {
  const core::Pose2 base = scene.basePose2();
  const SiteFrame f = SiteFrame::of(scene.data(), scene.mountSite(mount));
  return base.between(
      {f.position.x(), f.position.y(), std::atan2(f.rotation(1, 0), f.rotation(0, 0))});
}

// A mount site's full pose in the robot base's frame (a 3D lidar's mount).
inline Eigen::Isometry3d mountInBase3d(const sim::Scene& scene, const std::string& mount) {
  const SiteFrame f = SiteFrame::of(scene.data(), scene.mountSite(mount));
  Eigen::Isometry3d site = Eigen::Isometry3d::Identity();
  site.linear() = f.rotation;
  site.translation() = f.position;
  return core::toIsometry(scene.basePose(0.0)).inverse() * site;
}

}  // namespace slamsim::sensors
