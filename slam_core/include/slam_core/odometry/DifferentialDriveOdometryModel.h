#pragma once

#include "config/ConfigNode.h"
#include "slam_core/odometry/OdometryModel.h"

namespace slamsim::core {

// The noise of a differential drive's odometry. alpha1..alpha4 are those of the odometry motion
// model (Thrun, Burgard, Fox, Probabilistic Robotics, sec. 5.4, table 5.6): the variances of the
// rotation-translation-rotation an increment is decomposed into grow with the squares of those
// motions. The defaults are one setting for both Freiburg logs (docs/SLAM.md says how they were
// chosen); they describe a log's odometry at its scan rate, about 5 Hz.
struct DifferentialDriveNoise {
  double alpha1 = 0.05;    // rad^2 of rotation per rad^2 turned
  double alpha2 = 0.1;     // rad^2 of rotation per m^2 driven
  double alpha3 = 0.01;    // m^2 of translation per m^2 driven
  double alpha4 = 0.0001;  // m^2 of translation per rad^2 turned
  // Sigma of a sideways component, per metre of it: a differential drive cannot move sideways,
  // so what the odometry reports as sideways motion is slip or a bad reading, trusted no more
  // than this multiple of itself.
  double lateral = 1.0;
  // Sigma of every increment however small, on x and y (m) and on the heading (rad): what a
  // reading is wrong by whatever the base did (a log's jittered stamps shift a reading along
  // the path; a reading repeated while the base moves says it stood still).
  double floor_xy = 0.005;
  double floor_yaw = 0.003;

  // The scenario keys of slam.differential_noise (config/ConfigFields.h).
  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    f("alpha1", alpha1, Range::nonNegative());
    f("alpha2", alpha2, Range::nonNegative());
    f("alpha3", alpha3, Range::nonNegative());
    f("alpha4", alpha4, Range::nonNegative());
    f("lateral", lateral, Range::nonNegative());
    f("floor_xy", floor_xy, Range::positive());
    f("floor_yaw", floor_yaw, Range::positive());
  }
};

// A differential drive's odometry noise. The increment is read as the odometry motion model
// reads it: a rotation rot1 to the direction of travel, a translation along it, a rotation rot2
// to the final heading, each with an independent variance, carried into the body frame through
// the Jacobian of (x, y, yaw) = (t cos rot1, t sin rot1, rot1 + rot2). A differential base
// travels only in directions it faced during the increment, so rot1 is kept between the start
// and end headings; what the increment moved beyond that, perpendicular to the travel, is
// sideways slip with a sigma of `lateral` times itself.
class DifferentialDriveOdometryModel : public OdometryModel {
 public:
  explicit DifferentialDriveOdometryModel(const DifferentialDriveNoise& noise = {})
      : noise_(noise) {}

  DriveKind kind() const override { return DriveKind::kDifferential; }
  Eigen::Matrix3d covariance(const Pose2& delta) const override;

 private:
  DifferentialDriveNoise noise_;
};

}  // namespace slamsim::core
