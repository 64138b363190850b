#pragma once

#include <array>
#include <deque>
#include <optional>
#include <vector>

#include "config/ConfigNode.h"
#include "slam_core/graph/PoseGraph3d.h"
#include "slam_core/graph/PrismNoise.h"
#include "slam_core/lidar3d/LidarOdometry3d.h"
#include "slam_core/pipelines/OdometryBufferingPipeline.h"

namespace slamsim::core {

// Roll and pitch from the accelerometer: its specific force averaged over each keyframe
// interval is gravity's direction in the base when the base did not accelerate, which the
// magnitude tells (a mean within max_deviation of g). The IMU's axes are taken as the base's
// (the shipped robot's `imu` site is not rotated).
struct TsmGravitySettings {
  bool enabled = true;
  double sigma = 0.005;         // rad: vibration on the rollers, what the gate lets through
  double max_deviation = 0.05;  // m/s^2
  int min_samples = 20;         // per interval

  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    f("enabled", enabled);
    f("sigma", sigma, Range::closed(1e-5, 1.0));
    f("max_deviation", max_deviation, Range::positive());
    f("min_samples", min_samples, Range::closed(1, 1000000));
  }
};

struct TsmSettings {
  LidarOdometry3dSettings front_end;
  double keyframe_distance = 1.0;  // m travelled before a scan becomes a keyframe
  double keyframe_angle = 0.2;     // rad turned, likewise
  int optimize_every = 10;         // keyframes between optimisations (and one at the end)
  // Odometry edges: sigma = base + per_m * the step's length, on each axis: the front end's
  // error grows with the distance it registers over, and the base keeps a keyframe made by
  // turning on the spot from being taken as exact.
  double odometry_sigma_translation = 0.005;  // m
  double odometry_sigma_translation_per_m = 0.01;
  double odometry_sigma_rotation = 0.001;  // rad
  double odometry_sigma_rotation_per_m = 0.001;
  // Where the prism sits in the base frame. A setting, not a message field: the total station
  // reports where the prism is, not how it is mounted. Default: the shipped robot's `prism`
  // site (robots/mecanum/robot.xml), on the mast behind the centre.
  std::array<double, 3> prism_in_base{-0.08, 0.0, 0.32};
  PrismNoise prism;
  RobustLoss prism_loss = RobustLoss::kCauchy;
  double prism_loss_scale = 2.7955;  // in sigmas: the 95 % bound of chi-square with 3 dof
  TsmGravitySettings gravity;

  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    f.section("front_end", front_end);
    f("keyframe_distance", keyframe_distance, Range::positive());
    f("keyframe_angle", keyframe_angle, Range::positive());
    f("optimize_every", optimize_every, Range::closed(1, 100000));
    f("odometry_sigma_translation", odometry_sigma_translation, Range::positive());
    f("odometry_sigma_translation_per_m", odometry_sigma_translation_per_m, Range::nonNegative());
    f("odometry_sigma_rotation", odometry_sigma_rotation, Range::positive());
    f("odometry_sigma_rotation_per_m", odometry_sigma_rotation_per_m, Range::nonNegative());
    f("prism_in_base", prism_in_base, Range::closed(-10.0, 10.0));
    f.section("prism", prism);
    f.choice("prism_loss", prism_loss,
             {{"cauchy", RobustLoss::kCauchy},
              {"huber", RobustLoss::kHuber},
              {"none", RobustLoss::kNone}});
    f("prism_loss_scale", prism_loss_scale, Range::positive());
    f.section("gravity", gravity);
  }
  // Checks across keys, after fields(): the front end's.
  void validate(const config::ConfigNode& slam) const;
};

// `tsm`: 3D lidar SLAM with total-station constraints in an SE(3) pose graph.
//   Front end: LidarOdometry3d (lidar_odom_3d's odometry) on every 3D scan; a scan becomes a
//   keyframe (a graph vertex) after keyframe_distance or keyframe_angle, chained to the last
//   one by the registration's relative pose.
//   Prism factors: each observation of the prism is an absolute position factor on the prism
//   point at its stamp, on the two keyframes around it. The front end's own path gives the
//   base's motion from each keyframe to the stamp, so only the keyframes' corrections are
//   interpolated (slerp and lerp at the stamp's fraction of the interval), not the path. An
//   observation waits until a keyframe after it exists; one before the first keyframe is
//   dropped. Control points are not used yet. The survey's frame is the map frame: the
//   pipeline starts at the run's start pose in the world, and the survey is that world's.
//   Gravity: with an IMU, each keyframe interval whose mean specific force is gravity alone
//   gives a gravity factor at the interval's middle (TsmGravitySettings).
//   Back end: PoseGraph3d, the first keyframe held (it is the start pose), graduated Cauchy on
//   the prism factors, optimised every optimize_every keyframes and at finish().
// Online poses are the front end's corrected by the newest keyframe's correction; the final
// trajectory corrects each scan by the interpolated corrections of its keyframes (the prism
// factors' model). The 3D map is the front end's, uncorrected.
class TsmPipeline : public OdometryBufferingPipeline {
 public:
  TsmPipeline(const TsmSettings& settings, const Pose2& origin);

  void setStart3d(const Eigen::Isometry3d& base_at_start) override { start_ = base_at_start; }
  void finish() override;
  std::vector<PoseEstimate> trajectory() const override;
  std::vector<StampedPose3> trajectory3d() const override;
  OccupancyRaster map() const override { return {}; }
  std::vector<Eigen::Vector3f> mapCloud() const override;
  std::vector<PipelineCounter> counters() const override;

  const PoseGraph3d& graph() const { return graph_; }

 protected:
  OnlineEstimate consume(const CloudMessage& message) override;
  OnlineEstimate consume(const TotalStationMessage& message) override;
  OnlineEstimate consume(const ImuSample& sample) override;

 private:
  struct Keyframe {
    std::size_t scan = 0;  // index into scans_
    double time = 0.0;
    Eigen::Isometry3d odometry = Eigen::Isometry3d::Identity();  // the front end's pose
  };
  std::optional<LidarOdometry3d::WheelOdometry> wheelsAt(const PointCloud& cloud) const;
  bool keyframeDue(const Eigen::Isometry3d& pose) const;
  void addKeyframe(std::size_t scan);
  // Turns the waiting prism observations that now lie between two keyframes into factors.
  void attachBracketed();
  PositionFactor3d prismFactor(const TotalStationMessage& message, std::size_t from) const;
  // The gravity factor of the interval that keyframe `to` closes, when its IMU samples pass.
  void addGravity(std::size_t to);
  void optimise();
  // The keyframe's pose in the graph times its front-end pose's inverse.
  Eigen::Isometry3d correction(std::size_t keyframe) const;
  // A front-end pose at `time` corrected as the prism factors model it.
  Eigen::Isometry3d corrected(const Eigen::Isometry3d& odometry, double time) const;

  TsmSettings settings_;
  Eigen::Isometry3d start_;
  std::optional<LidarOdometry3d> odometry_;
  std::vector<StampedPose3> scans_;  // the front end's pose at each scan
  std::vector<Keyframe> keyframes_;
  PoseGraph3d graph_;
  std::deque<TotalStationMessage> waiting_;
  std::size_t keyframes_at_last_optimisation_ = 0;
  PoseGraph3dSummary last_summary_;
  int optimisations_ = 0;
  int prism_observations_ = 0;
  int prism_unbracketed_ = 0;
  int control_point_observations_ = 0;
  Eigen::Vector3d accel_sum_ = Eigen::Vector3d::Zero();  // since the last keyframe
  int accel_samples_ = 0;
  int gravity_rejected_ = 0;  // intervals the gate refused
};

}  // namespace slamsim::core
