#include "slam_core/pipelines/GraphSlamPipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "slam_core/io/G2oFile.h"
#include "slam_core/scan_matching/PointToLineIcp.h"

namespace slamsim::core {
namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Eigen::Matrix3d diagonalInformation(double sigma_translation, double sigma_rotation) {
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  information(0, 0) = information(1, 1) = 1.0 / (sigma_translation * sigma_translation);
  information(2, 2) = 1.0 / (sigma_rotation * sigma_rotation);
  return information;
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

// A group of consecutive keyframes whose points, in the frame of its first keyframe (the
// anchor), are what later keyframes are matched against to close loops.
struct GraphSlamPipeline::Submap {
  int anchor = 0;                                    // keyframe id
  int last = 0;                                      // newest keyframe id in it
  std::vector<Eigen::Vector2d> points;               // anchor frame
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // anchor frame
  bool finished = false;
  std::unique_ptr<BranchAndBoundMatcher> matcher;  // see matcherOf()
  std::uint64_t matcher_used = 0;
  std::unique_ptr<LocalMap2d> icp_map;
};

GraphSlamPipeline::GraphSlamPipeline(const GraphSlamSettings& settings, const Pose2& origin)
    : settings_(settings), front_end_(settings.front_end) {
  front_end_.setInitialPose(origin);
}

GraphSlamPipeline::~GraphSlamPipeline() = default;

PoseEstimate GraphSlamPipeline::addScan(const LidarScan& scan, const Pose2& laser_in_base) {
  const std::optional<OdometryReading> odometry = odometry_.atOrBefore(scan.time);
  const Pose2 front_end_pose =
      front_end_.process(scan, odometry ? std::optional<Pose2>(odometry->pose) : std::nullopt,
                         laser_in_base, odometry ? odometry->velocity : std::nullopt);
  if (!front_end_of_scan_.empty()) {
    travelled_ += front_end_of_scan_.back().distanceTo(front_end_pose);
  }
  front_end_of_scan_.push_back(front_end_pose);
  scan_times_.push_back(scan.time);
  scans_.add(scan, laser_in_base, odometry ? odometry->velocity : std::nullopt);
  if (isKeyframe(front_end_pose)) {
    addKeyframe(scan, front_end_pose, laser_in_base,
                odometry ? odometry->velocity : std::optional<Twist2>());
  }
  keyframe_of_scan_.push_back(static_cast<int>(keyframes_.size()) - 1);
  return {scan.time, correction_.compose(front_end_pose)};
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
  // De-skewed to the first beam like the front end's points, the instant the pose refers to.
  k.points = front_end_.scanPoints(scan, velocity, laser_in_base);
  const int id = graph_.addVertex(correction_.compose(front_end_pose));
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
  addToSubmap(id);
  if (id % settings_.loop_closure.every_keyframes == 0) searchLoopClosures(id);
  ++keyframes_since_optimization_;
  if (pending_closures_ > 0 && keyframes_since_optimization_ >= settings_.optimize_every) {
    optimize();
  }
}

void GraphSlamPipeline::addToSubmap(int keyframe) {
  if (submaps_.empty() || submaps_.back()->finished) {
    auto submap = std::make_unique<Submap>();
    submap->anchor = keyframe;
    submaps_.push_back(std::move(submap));
  }
  Submap& s = *submaps_.back();
  const Keyframe& k = keyframes_[keyframe];
  // Within a submap the front end's relative poses are trusted as they are.
  const Pose2 sensor = keyframes_[s.anchor].front_end.between(k.front_end).compose(k.laser_in_base);
  // Far points are sparse and noisy, and they would stretch the submap's grids (memory grows
  // with the square of the extent); the search leaves them out of the query scans too.
  std::vector<Eigen::Vector2d> near;
  near.reserve(k.points.size());
  for (const Eigen::Vector2d& p : k.points) {
    if (p.norm() <= settings_.loop_closure.max_range) near.push_back(p);
  }
  const std::vector<Eigen::Vector2d> points = transformed(near, sensor);
  s.points.insert(s.points.end(), points.begin(), points.end());
  s.last = keyframe;
  if (s.last - s.anchor + 1 < settings_.submap_keyframes) return;
  s.points = voxelDownsample(s.points, settings_.submap_voxel);
  s.centre.setZero();
  for (const Eigen::Vector2d& p : s.points) s.centre += p;
  if (!s.points.empty()) s.centre /= static_cast<double>(s.points.size());
  s.icp_map = std::make_unique<LocalMap2d>(1, settings_.submap_voxel);
  s.icp_map->addKeyScan(s.points);
  s.finished = true;
}

void GraphSlamPipeline::searchLoopClosures(int keyframe) {
  const LoopClosureSettings& lc = settings_.loop_closure;
  const auto start = std::chrono::steady_clock::now();
  const double since_closure = travelled_ - travelled_at_closure_;
  const double radius = lc.search_radius + lc.radius_growth * since_closure;
  const double linear =
      std::min(lc.max_linear_window, lc.linear_window + lc.window_growth * since_closure);
  const double angular =
      std::min(lc.max_angular_window, lc.angular_window + lc.window_growth * since_closure);
  const Pose2 here = globalPose(keyframe);
  std::vector<std::pair<double, Submap*>> candidates;
  for (const auto& s : submaps_) {
    if (!s->finished || keyframe - s->last < lc.min_keyframe_gap) continue;
    const Pose2 anchor = globalPose(s->anchor);
    const Pose2 centre = anchor.compose({s->centre.x(), s->centre.y(), 0.0});
    const double d = here.distanceTo(centre);
    if (d <= radius) candidates.emplace_back(d, s.get());
  }
  // Nearest first; ties (equal distances) in submap order, so the choice is deterministic.
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  if (candidates.size() > static_cast<size_t>(lc.max_candidates)) {
    candidates.resize(lc.max_candidates);
  }
  if (!candidates.empty()) ++searches_;
  for (const auto& [distance, submap] : candidates) {
    if (tryClosure(keyframe, *submap, linear, angular)) break;
  }
  search_seconds_ += secondsSince(start);
}

const BranchAndBoundMatcher& GraphSlamPipeline::matcherOf(Submap& submap) {
  // A living-room lap revisits a handful of places; 32 sets of grids cover several laps' worth
  // of candidates (a 10 x 8 m submap's grids take about 0.4 MB).
  constexpr int kKeptMatchers = 32;
  submap.matcher_used = ++matcher_uses_;
  if (submap.matcher) return *submap.matcher;
  BranchAndBoundSettings bnb;
  bnb.resolution = settings_.submap_voxel;
  bnb.sigma = settings_.submap_voxel;
  submap.matcher = std::make_unique<BranchAndBoundMatcher>(submap.points, bnb);
  ++matcher_builds_;
  if (++matchers_built_ > kKeptMatchers) {
    Submap* oldest = nullptr;
    for (const auto& s : submaps_) {
      if (s->matcher && (oldest == nullptr || s->matcher_used < oldest->matcher_used)) {
        oldest = s.get();
      }
    }
    oldest->matcher.reset();
    --matchers_built_;
  }
  return *submap.matcher;
}

bool GraphSlamPipeline::tryClosure(int keyframe, Submap& submap, double linear_window,
                                   double angular_window) {
  const LoopClosureSettings& lc = settings_.loop_closure;
  const Keyframe& k = keyframes_[keyframe];
  std::vector<Eigen::Vector2d> points;
  points.reserve(k.points.size());
  for (const Eigen::Vector2d& p : k.points) {
    if (p.norm() <= lc.max_range) points.push_back(p);
  }
  if (points.size() < 20) return false;
  // The guess: where the current estimates put the scan's sensor in the submap's frame.
  const Pose2 guess =
      globalPose(submap.anchor).between(globalPose(keyframe)).compose(k.laser_in_base);
  Pose2 found;
  double score = 0.0;
  if (!matcherOf(submap).match(points, guess, linear_window, angular_window, lc.threshold, &found,
                               &score)) {
    return false;
  }
  ++candidates_found_;
  const IcpResult refined = matchPointToLine(points, *submap.icp_map, found);
  if (!refined.ok || refined.pose.distanceTo(found) > lc.max_refinement) {
    ++refinements_rejected_;
    return false;
  }
  PoseGraphEdge edge;
  edge.from = submap.anchor;
  edge.to = keyframe;
  edge.measurement = refined.pose.compose(k.laser_in_base.inverse());
  edge.information = diagonalInformation(lc.sigma_translation, lc.sigma_rotation);
  edge.loop_closure = true;
  graph_.addEdge(edge);
  largest_pending_chi2_ = std::max(largest_pending_chi2_, whitenedSquaredError(edge));
  closures_.push_back({keyframes_[submap.anchor].scan, k.scan, edge.measurement});
  travelled_at_closure_ = travelled_;
  ++pending_closures_;
  return true;
}

void GraphSlamPipeline::optimize() {
  const auto start = std::chrono::steady_clock::now();
  PoseGraphOptions options;
  options.loop_closure_loss =
      settings_.loop_closure.loss == "huber" ? RobustLoss::kHuber : RobustLoss::kCauchy;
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
  return {{"keyframes", static_cast<double>(keyframes_.size())},
          {"submaps", static_cast<double>(submaps_.size())},
          {"submap_matcher_builds", static_cast<double>(matcher_builds_)},
          {"loop_searches", static_cast<double>(searches_)},
          {"closures_found", static_cast<double>(candidates_found_)},
          {"closures_rejected_by_refinement", static_cast<double>(refinements_rejected_)},
          {"closures_accepted", static_cast<double>(closures_.size())},
          {"closures_downweighted", static_cast<double>(downweighted)},
          {"optimizations", static_cast<double>(optimizations_)},
          {"graduated_optimizations", static_cast<double>(graduated_optimizations_)},
          {"front_end_failed_matches", static_cast<double>(front_end_.failedMatches())},
          {"optimization_time_s", optimization_seconds_, true},
          {"last_optimization_time_s", last_optimization_seconds_, true},
          {"loop_search_time_s", search_seconds_, true}};
}

std::vector<PipelineFile> GraphSlamPipeline::files() const {
  return {{"graph.g2o", formatG2o(graph_)}};
}

}  // namespace slamsim::core
