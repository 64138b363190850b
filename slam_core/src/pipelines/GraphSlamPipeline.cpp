#include "slam_core/pipelines/GraphSlamPipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "slam_core/graph/PathUncertainty.h"
#include "slam_core/io/G2oFile.h"
#include "slam_core/scan_matching/LocalMap2d.h"

namespace slamsim::core {
namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Closures whose whitened error is within this many loss scales of the estimate are optimised
// without the graduated schedule.
constexpr double kGraduateAboveSigmas = 3.0;

std::vector<Eigen::Vector2d> transformed(const std::vector<Eigen::Vector2d>& points,
                                         const Pose2& pose) {
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  std::vector<Eigen::Vector2d> out;
  out.reserve(points.size());
  for (const Eigen::Vector2d& p : points) {
    out.emplace_back(c * p.x() - s * p.y() + pose.x, s * p.x() + c * p.y() + pose.y);
  }
  return out;
}

}  // namespace

GraphSlamPipeline::GraphSlamPipeline(const GraphSlamSettings& settings, const Pose2& origin)
    : settings_(settings),
      front_end_(settings.front_end),
      loop_closure_(settings.loop_closure, settings.submap_voxel) {
  front_end_.setInitialPose(origin);
}

GraphSlamPipeline::~GraphSlamPipeline() = default;

OnlineEstimate GraphSlamPipeline::consume(const ScanMessage& message) {
  const LidarScan& scan = message.scan;
  const Pose2& laser_in_base = message.laser_in_base;
  const std::optional<OdometryReading> odometry = odometryAtOrBefore(scan.time);
  const Pose2 front_end_pose =
      front_end_.process(scan, odometry ? std::optional<Pose2>(odometry->pose) : std::nullopt,
                         laser_in_base, odometry ? odometry->velocity : std::nullopt);
  front_end_of_scan_.push_back(front_end_pose);
  scan_times_.push_back(scan.time);
  scans_.add(scan, laser_in_base, odometry ? odometry->velocity : std::nullopt);
  if (isKeyframe(front_end_pose)) {
    addKeyframe(scan, front_end_pose, laser_in_base,
                odometry ? odometry->velocity : std::optional<Twist2>());
  }
  keyframe_of_scan_.push_back(static_cast<int>(keyframes_.size()) - 1);
  return PoseEstimate{scan.time, correction_.compose(front_end_pose)};
}

bool GraphSlamPipeline::isKeyframe(const Pose2& front_end_pose) const {
  if (keyframes_.empty()) return true;
  const Pose2 step = keyframes_.back().front_end.between(front_end_pose);
  return std::hypot(step.x, step.y) >= settings_.keyframe_distance ||
         std::abs(step.yaw) >= settings_.keyframe_angle;
}

double GraphSlamPipeline::whitenedSquaredError(const PoseGraphEdge& edge) const {
  const Pose2 predicted = graph_.vertex(edge.from).between(graph_.vertex(edge.to));
  const Pose2 e = edge.measurement.between(predicted);
  const Eigen::Vector3d r(e.x, e.y, normalizeAngle(e.yaw));
  return r.dot(edge.information * r);
}

Eigen::Matrix3d GraphSlamPipeline::odometryInformation(const Pose2& step) const {
  const double d = std::hypot(step.x, step.y);
  return diagonalInformation(
      settings_.odometry_sigma_translation + settings_.odometry_sigma_translation_per_m * d,
      settings_.odometry_sigma_rotation + settings_.odometry_sigma_rotation_per_m * d);
}

void GraphSlamPipeline::addKeyframe(const LidarScan& scan, const Pose2& front_end_pose,
                                    const Pose2& laser_in_base,
                                    const std::optional<Twist2>& velocity) {
  Keyframe k;
  k.scan = front_end_of_scan_.size() - 1;
  k.front_end = front_end_pose;
  k.laser_in_base = laser_in_base;
  LoopClosureQuery query;
  // De-skewed to the first beam like the front end's points, the instant the pose refers to.
  query.points = front_end_.scanPoints(scan, velocity, laser_in_base);
  query.sensor_in_node = laser_in_base;
  const int id = graph_.addVertex(correction_.compose(front_end_pose));
  query.node = id;
  if (!keyframes_.empty()) {
    const Pose2 step = keyframes_.back().front_end.between(front_end_pose);
    PoseGraphEdge edge;
    edge.from = id - 1;
    edge.to = id;
    edge.measurement = step;
    edge.information = odometryInformation(step);
    graph_.addEdge(edge);
  }
  keyframes_.push_back(std::move(k));
  addToSubmap(id, query.points);
  if (id % settings_.loop_closure.every_keyframes == 0) closeLoops(query);
  ++keyframes_since_optimization_;
  if (pending_closures_ > 0 && keyframes_since_optimization_ >= settings_.optimize_every) {
    optimize();
  }
}

void GraphSlamPipeline::addToSubmap(int keyframe, const std::vector<Eigen::Vector2d>& points) {
  if (!open_submap_) open_submap_ = OpenSubmap{keyframe, {}};
  OpenSubmap& s = *open_submap_;
  const Keyframe& k = keyframes_[keyframe];
  // Within a submap the front end's relative poses are trusted as they are.
  const Pose2 sensor = keyframes_[s.anchor].front_end.between(k.front_end).compose(k.laser_in_base);
  // Far points are sparse and noisy, and they would stretch the submap's grids (memory grows
  // with the square of the extent); the search leaves them out of the query scans too.
  const std::vector<Eigen::Vector2d> near =
      transformed(pointsWithinRange(points, settings_.loop_closure.max_range), sensor);
  s.points.insert(s.points.end(), near.begin(), near.end());
  if (keyframe - s.anchor + 1 < settings_.submap_keyframes) return;
  loop_closure_.addSubmap(s.anchor, keyframe, voxelDownsample(s.points, settings_.submap_voxel));
  open_submap_.reset();
}

void GraphSlamPipeline::closeLoops(const LoopClosureQuery& query) {
  if (loop_closure_.submapCount() == 0) return;
  // Beyond the caps' sigmas every submap gets the widest window: no need to expand further.
  const LoopClosureSettings& lc = settings_.loop_closure;
  const double widest = std::max(lc.linear_window, lc.max_linear_window) / lc.window_sigmas;
  const PathUncertainty uncertainty(graph_, query.node, widest * widest);
  const std::optional<LoopClosureConstraint> found =
      loop_closure_.search(query, graph_.vertices(), &uncertainty);
  if (!found) return;
  PoseGraphEdge edge;
  edge.from = found->from;
  edge.to = found->to;
  edge.measurement = found->relative;
  edge.information = found->information;
  edge.loop_closure = true;
  graph_.addEdge(edge);
  largest_pending_chi2_ = std::max(largest_pending_chi2_, whitenedSquaredError(edge));
  closures_.push_back({keyframes_[edge.from].scan, keyframes_[edge.to].scan, edge.measurement});
  ++pending_closures_;
}

void GraphSlamPipeline::optimize() {
  const auto start = std::chrono::steady_clock::now();
  PoseGraphOptions options;
  const std::string& loss = settings_.loop_closure.loss;
  options.loop_closure_loss = loss == "huber"  ? RobustLoss::kHuber
                              : loss == "none" ? RobustLoss::kNone
                                               : RobustLoss::kCauchy;
  options.loop_closure_loss_scale = settings_.loop_closure.loss_scale;
  // The graduated schedule (several solves) is only needed when a closure is far from the
  // current estimate (after a long loop), where the narrow loss would reject it outright.
  // Closures that agree with the estimate are judged at once (one solve, 20x cheaper), and
  // the closures judged before keep their weights.
  const double wide = kGraduateAboveSigmas * settings_.loop_closure.loss_scale;
  options.graduated_loss = optimizations_ == 0 || largest_pending_chi2_ > wide * wide;
  if (options.graduated_loss) ++graduated_optimizations_;
  const PoseGraphSummary summary = graph_.optimize(options);
  largest_pending_chi2_ = 0.0;
  last_residuals_ = summary.loop_closures;
  // The front end keeps its own frame; from now on its poses are mapped through the newest
  // keyframe's correction.
  const Keyframe& last = keyframes_.back();
  correction_ =
      globalPose(static_cast<int>(keyframes_.size()) - 1).compose(last.front_end.inverse());
  pending_closures_ = 0;
  keyframes_since_optimization_ = 0;
  ++optimizations_;
  last_optimization_seconds_ = secondsSince(start);
  optimization_seconds_ += last_optimization_seconds_;
}

void GraphSlamPipeline::finish() {
  if (pending_closures_ > 0 || optimizations_ == 0) {
    if (!closures_.empty()) optimize();
  }
}

std::vector<PoseEstimate> GraphSlamPipeline::trajectory() const {
  std::vector<PoseEstimate> out;
  out.reserve(front_end_of_scan_.size());
  for (size_t i = 0; i < front_end_of_scan_.size(); ++i) {
    const int k = keyframe_of_scan_[i];
    const Pose2 offset = keyframes_[k].front_end.between(front_end_of_scan_[i]);
    out.push_back({scan_times_[i], globalPose(k).compose(offset)});
  }
  return out;
}

OccupancyRaster GraphSlamPipeline::map() const {
  std::vector<Pose2> poses;
  poses.reserve(front_end_of_scan_.size());
  for (const PoseEstimate& p : trajectory()) poses.push_back(p.pose);
  return scans_.render(poses);
}

std::vector<PipelineCounter> GraphSlamPipeline::counters() const {
  int downweighted = 0;
  for (const LoopClosureResidual& r : last_residuals_) {
    if (r.weight < 0.5) ++downweighted;
  }
  const LoopClosureStats& search = loop_closure_.stats();
  const MotionPrior& prior = front_end_.motionPrior();
  const size_t submaps = loop_closure_.submapCount() + (open_submap_ ? 1 : 0);
  return {{"keyframes", static_cast<double>(keyframes_.size())},
          {"submaps", static_cast<double>(submaps)},
          {"submap_matcher_builds", static_cast<double>(search.matcher_builds)},
          {"loop_searches", static_cast<double>(search.searches)},
          {"closures_found", static_cast<double>(search.matches)},
          {"closures_rejected_as_ambiguous", static_cast<double>(search.rejected_as_ambiguous)},
          {"closures_rejected_by_refinement", static_cast<double>(search.rejected_by_refinement)},
          {"closures_accepted", static_cast<double>(closures_.size())},
          {"closures_downweighted", static_cast<double>(downweighted)},
          {"optimizations", static_cast<double>(optimizations_)},
          {"graduated_optimizations", static_cast<double>(graduated_optimizations_)},
          {"front_end_failed_matches", static_cast<double>(front_end_.failedMatches())},
          {"front_end_refused_matches", static_cast<double>(front_end_.refusedMatches())},
          {"front_end_recovered_matches", static_cast<double>(front_end_.recoveredMatches())},
          {"stale_odometry_readings", static_cast<double>(prior.staleReadings())},
          {"rejected_odometry_readings", static_cast<double>(prior.rejectedReadings())},
          {"front_end_moving_scan_points", static_cast<double>(front_end_.movingScanPoints())},
          {"front_end_removed_map_points", static_cast<double>(front_end_.removedMapPoints())},
          {"optimization_time_s", optimization_seconds_, true},
          {"last_optimization_time_s", last_optimization_seconds_, true},
          {"loop_search_time_s", search.seconds, true}};
}

std::vector<PipelineFile> GraphSlamPipeline::files() const {
  return {{"graph.g2o", formatG2o(graph_)}};
}

}  // namespace slamsim::core
