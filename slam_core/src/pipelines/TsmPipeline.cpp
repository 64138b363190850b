#include "slam_core/pipelines/TsmPipeline.h"

#include <algorithm>
#include <cmath>

#include "slam_core/geometry/TrajectoryInterpolation.h"
#include "slam_core/pipelines/LidarOdometry3dPipeline.h"

namespace slamsim::core {
namespace {

Eigen::Isometry3d isometry(const StampedPose3& pose) {
  Eigen::Isometry3d out = toIsometry(pose);
  out.linear() = pose.orientation.normalized().toRotationMatrix();
  return out;
}

StampedPose3 stamped(const Eigen::Isometry3d& pose, double time) {
  StampedPose3 out;
  out.time = time;
  out.position = pose.translation();
  out.orientation = Eigen::Quaterniond(pose.rotation());
  return out;
}

}  // namespace

void TsmSettings::validate(const config::ConfigNode& slam) const {
  front_end.validate(slam.child("front_end"));
}

TsmPipeline::TsmPipeline(const TsmSettings& settings, const Pose2& origin)
    : settings_(settings), start_(Eigen::Isometry3d::Identity()) {
  start_.translation() = Eigen::Vector3d(origin.x, origin.y, 0.0);
  start_.linear() = Eigen::AngleAxisd(origin.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

std::optional<LidarOdometry3d::WheelOdometry> TsmPipeline::wheelsAt(const PointCloud& cloud) const {
  if (!settings_.front_end.wheel_odometry) return std::nullopt;
  const double time = LidarOdometry3d::scanEnd(cloud);
  return wheelOdometryAt(odometryAtOrBefore(time), time);
}

OnlineEstimate TsmPipeline::consume(const CloudMessage& message) {
  if (!odometry_) odometry_.emplace(settings_.front_end, start_);
  const LidarOdometry3d::Registration r =
      odometry_->process(message.cloud, message.sensor_in_base, wheelsAt(message.cloud));
  scans_.push_back(stamped(r.pose, r.time));
  if (keyframeDue(r.pose)) addKeyframe(scans_.size() - 1);
  attachBracketed();
  if (keyframes_.size() >=
      keyframes_at_last_optimisation_ + static_cast<std::size_t>(settings_.optimize_every)) {
    optimise();
  }
  // What a robot would act on: the newest correction the back end knows.
  return stamped(correction(keyframes_.size() - 1) * r.pose, r.time);
}

OnlineEstimate TsmPipeline::consume(const TotalStationMessage& message) {
  if (message.observation.target != "prism") {
    ++control_point_observations_;  // control points as key points: not yet
    return {};
  }
  ++prism_observations_;
  waiting_.push_back(message);
  attachBracketed();
  return {};
}

OnlineEstimate TsmPipeline::consume(const ImuSample& sample) {
  accel_sum_ += sample.accel;
  ++accel_samples_;
  return {};
}

bool TsmPipeline::keyframeDue(const Eigen::Isometry3d& pose) const {
  if (keyframes_.empty()) return true;
  const Eigen::Isometry3d step = keyframes_.back().odometry.inverse() * pose;
  return step.translation().norm() >= settings_.keyframe_distance ||
         Eigen::AngleAxisd(step.rotation()).angle() >= settings_.keyframe_angle;
}

void TsmPipeline::addKeyframe(std::size_t scan) {
  Keyframe keyframe{scan, scans_[scan].time, isometry(scans_[scan])};
  // New keyframes start where the newest correction puts them, so the drift a prism factor
  // sees at the next optimisation is only the front end's since the last one.
  const Eigen::Isometry3d initial = keyframes_.empty()
                                        ? keyframe.odometry
                                        : correction(keyframes_.size() - 1) * keyframe.odometry;
  const int id = graph_.addVertex(initial);
  if (!keyframes_.empty()) {
    RelativePoseEdge3d edge;
    edge.from = id - 1;
    edge.to = id;
    edge.measurement = keyframes_.back().odometry.inverse() * keyframe.odometry;
    const double length = edge.measurement.translation().norm();
    edge.information = diagonalInformation3d(
        settings_.odometry_sigma_translation + settings_.odometry_sigma_translation_per_m * length,
        settings_.odometry_sigma_rotation + settings_.odometry_sigma_rotation_per_m * length);
    graph_.addEdge(edge);
  }
  keyframes_.push_back(keyframe);
  if (keyframes_.size() > 1) addGravity(keyframes_.size() - 1);
  accel_sum_.setZero();
  accel_samples_ = 0;
}

void TsmPipeline::addGravity(std::size_t to) {
  constexpr double kGravity = 9.81;  // m/s^2, the simulator's
  const TsmGravitySettings& g = settings_.gravity;
  if (!g.enabled || accel_samples_ < g.min_samples) return;
  const Eigen::Vector3d mean = accel_sum_ / accel_samples_;
  if (std::abs(mean.norm() - kGravity) > g.max_deviation) {
    ++gravity_rejected_;
    return;
  }
  const Keyframe& a = keyframes_[to - 1];
  const Keyframe& b = keyframes_[to];
  const double time = 0.5 * (a.time + b.time);
  const Eigen::Isometry3d base = isometry(*interpolate(scans_, time));
  GravityFactor3d f;
  f.from = static_cast<int>(to - 1);
  f.to = static_cast<int>(to);
  f.fraction = 0.5;
  f.from_offset = a.odometry.inverse() * base;
  f.to_offset = b.odometry.inverse() * base;
  f.up_in_body = mean.normalized();
  f.sigma = g.sigma;
  graph_.addGravityFactor(f);
}

void TsmPipeline::attachBracketed() {
  while (!waiting_.empty()) {
    const double time = waiting_.front().stamp();
    if (keyframes_.empty() || time >= keyframes_.back().time) return;  // waits for a keyframe
    if (time < keyframes_.front().time) {
      ++prism_unbracketed_;  // before the first scan: no pose to hang it on
    } else {
      const auto after = std::upper_bound(keyframes_.begin(), keyframes_.end(), time,
                                          [](double t, const Keyframe& k) { return t < k.time; });
      const auto from = static_cast<std::size_t>(after - keyframes_.begin()) - 1;
      graph_.addPositionFactor(prismFactor(waiting_.front(), from));
    }
    waiting_.pop_front();
  }
}

PositionFactor3d TsmPipeline::prismFactor(const TotalStationMessage& message,
                                          std::size_t from) const {
  const Keyframe& a = keyframes_[from];
  const Keyframe& b = keyframes_[from + 1];
  const double time = message.stamp();
  // The front end's scans cover every instant between two keyframes (both are scans).
  const Eigen::Isometry3d base = isometry(*interpolate(scans_, time));
  PositionFactor3d f;
  f.from = static_cast<int>(from);
  f.to = static_cast<int>(from + 1);
  f.fraction = std::clamp((time - a.time) / (b.time - a.time), 0.0, 1.0);
  f.from_offset = a.odometry.inverse() * base;
  f.to_offset = b.odometry.inverse() * base;
  f.point_in_body = Eigen::Vector3d(settings_.prism_in_base[0], settings_.prism_in_base[1],
                                    settings_.prism_in_base[2]);
  f.measured = message.observation.position;
  f.information = prismCovariance(message, settings_.prism).inverse();
  return f;
}

void TsmPipeline::optimise() {
  keyframes_at_last_optimisation_ = keyframes_.size();
  if (graph_.positionFactors().empty()) return;  // nothing but the front end's own chain
  PoseGraph3dOptions options;
  options.position_loss = settings_.prism_loss;
  options.position_loss_scale = settings_.prism_loss_scale;
  last_summary_ = graph_.optimize(options);
  ++optimisations_;
}

Eigen::Isometry3d TsmPipeline::correction(std::size_t keyframe) const {
  return graph_.vertex(static_cast<int>(keyframe)) * keyframes_[keyframe].odometry.inverse();
}

Eigen::Isometry3d TsmPipeline::corrected(const Eigen::Isometry3d& odometry, double time) const {
  const auto after = std::upper_bound(keyframes_.begin(), keyframes_.end(), time,
                                      [](double t, const Keyframe& k) { return t < k.time; });
  if (after == keyframes_.end()) return correction(keyframes_.size() - 1) * odometry;
  if (after == keyframes_.begin()) return correction(0) * odometry;
  const auto to = static_cast<std::size_t>(after - keyframes_.begin());
  const double fraction =
      (time - keyframes_[to - 1].time) / (after->time - keyframes_[to - 1].time);
  return interpolatePose(correction(to - 1) * odometry, correction(to) * odometry, fraction);
}

void TsmPipeline::finish() {
  if (keyframes_.empty()) return;
  if (keyframes_.back().scan + 1 != scans_.size()) addKeyframe(scans_.size() - 1);
  attachBracketed();
  prism_unbracketed_ += static_cast<int>(waiting_.size());  // after the last scan
  waiting_.clear();
  optimise();
}

std::vector<StampedPose3> TsmPipeline::trajectory3d() const {
  std::vector<StampedPose3> out;
  out.reserve(scans_.size());
  for (const StampedPose3& scan : scans_) {
    out.push_back(stamped(corrected(isometry(scan), scan.time), scan.time));
  }
  return out;
}

std::vector<PoseEstimate> TsmPipeline::trajectory() const {
  std::vector<PoseEstimate> out;
  for (const StampedPose3& p : trajectory3d()) out.push_back({p.time, toPose2(p)});
  return out;
}

std::vector<Eigen::Vector3f> TsmPipeline::mapCloud() const {
  return odometry_ ? odometry_->map().centroids() : std::vector<Eigen::Vector3f>{};
}

std::vector<PipelineCounter> TsmPipeline::counters() const {
  int outliers = 0;
  for (const PositionResidual& r : last_summary_.positions) outliers += r.weight < 0.5 ? 1 : 0;
  std::vector<PipelineCounter> out = {
      {"keyframes", static_cast<double>(keyframes_.size())},
      {"prism_observations", static_cast<double>(prism_observations_)},
      {"prism_factors", static_cast<double>(graph_.positionFactors().size())},
      {"prism_unbracketed", static_cast<double>(prism_unbracketed_)},
      {"prism_outliers", static_cast<double>(outliers)},  // weight below one half at the end
      {"control_point_observations", static_cast<double>(control_point_observations_)},
      {"gravity_factors", static_cast<double>(graph_.gravityFactors().size())},
      {"gravity_rejected", static_cast<double>(gravity_rejected_)},
      {"optimisations", static_cast<double>(optimisations_)},
      {"final_cost", last_summary_.final_cost}};
  if (odometry_) {
    out.push_back(
        {"unconverged_registrations", static_cast<double>(odometry_->unconvergedRegistrations())});
    out.push_back({"mean_icp_iterations", odometry_->meanIterations()});
  }
  return out;
}

}  // namespace slamsim::core
