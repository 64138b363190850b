#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>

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

}  // namespace slamsim::sensors
