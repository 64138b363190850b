#include "harness/run/SlamFeed.h"

#include <stdexcept>

#include "sensors_sim/WorldSurfaceSampler.h"
#include "sim/ResourceLocator.h"
#include "slam_core/geometry/TrajectoryInterpolation.h"
#include "slam_core/io/MapServerFormat.h"

namespace slamsim::harness {

namespace {

std::vector<core::StampedPose3> toStamped(const std::vector<core::PoseEstimate>& poses) {
  std::vector<core::StampedPose3> out;
  out.reserve(poses.size());
  for (const core::PoseEstimate& p : poses) out.push_back(core::toPose3(p.pose, p.time));
  return out;
}

}  // namespace

std::vector<Eigen::Vector3f> referenceSurfaces(const mjModel* model, const mjData* data,
                                               const Eigen::AlignedBox3d& region) {
  sensors::SurfaceSampling sampling;
  sampling.spacing = 0.05;  // m
  sampling.region = region;
  return sensors::sampleWorldSurfaces(model, data, sampling);
}

SlamFeed::SlamFeed(std::unique_ptr<core::SlamPipeline> pipeline, const core::PipelineInputs& inputs,
                   SlamInputSink* log)
    : pipeline_(std::move(pipeline)), inputs_(inputs), log_(log) {}

void SlamFeed::start3d(const Eigen::Isometry3d& base_at_start) {
  if (log_) log_->start3d(base_at_start);
  if (pipeline_) pipeline_->setStart3d(base_at_start);
}

void SlamFeed::scanTruth(double start, const core::Pose2& at_start, double end,
                         const core::Pose2& at_end) {
  if (log_) log_->scanTruth(start, at_start, end, at_end);
  if (!pipeline_ || !inputs_.used().contains(core::MessageKind::kLidar2d)) return;
  truth_.add(start, at_start);
  truth_.add(end, at_end);
}

void SlamFeed::message(const core::SlamMessage& message, const MessageTruth& truth) {
  if (log_) log_->message(message, truth);
  if (!pipeline_ || !inputs_.used().contains(core::kindOf(message))) return;
  const core::OnlineEstimate estimate = pipeline_->add(message);
  if (const auto* e = std::get_if<core::PoseEstimate>(&estimate)) keepOnline2d(*e, truth);
  if (const auto* e = std::get_if<core::StampedPose3>(&estimate)) keepOnline3d(*e, truth);
}

// A 2D scan's estimate is scored against the base at its first beam; loop closures name scans
// by the index the pipeline saw.
void SlamFeed::keepOnline2d(const core::PoseEstimate& estimate, const MessageTruth& truth) {
  truth_.addScanStart(*truth.base2d);
  online_.push_back(estimate);
}

// A 3D scan is scored against the true pose of the step that cast its last rays, stamped with
// the time the pipeline gave its estimate.
void SlamFeed::keepOnline3d(const core::StampedPose3& estimate, const MessageTruth& truth) {
  core::StampedPose3 stamped = *truth.base3d;
  stamped.time = estimate.time;
  truth3d_.push_back(stamped);
  online3d_.push_back(estimate);
  truth_.add(estimate.time, *truth.base2d);
  online_.push_back({estimate.time, core::toPose2(estimate)});
}

void SlamFeed::finish(RunResult& result, const std::string& floorplan_yaml,
                      const SurfaceSampler& sample) {
  if (!pipeline_) return;
  pipeline_->finish();
  const std::vector<core::PoseEstimate> final_poses = pipeline_->trajectory();
  result.estimate = pipeline_->trajectory3d();
  result.estimate_online = inputs_.in3d() ? online3d_ : toStamped(online_);
  final_pairs_ = truth_.pair(final_poses);
  online_pairs_ = truth_.pair(online_);
  result.trajectory_errors = core::evaluateTrajectory(final_pairs_);
  result.online_errors = core::evaluateTrajectory(online_pairs_);
  result.slam_counters = pipeline_->counters();
  result.slam_files = pipeline_->files();
  result.loop_closures = core::labelLoopClosures(pipeline_->loopClosures(), truth_.atScanStart());
  if (inputs_.in3d()) {
    scoreTrajectory3d(result);
    scoreMapCloud(result, sample);
  }
  core::OccupancyRaster map = pipeline_->map();
  if (map.width() == 0) return;  // a pipeline with a 3D map only
  result.map = std::move(map);
  if (sim::fileExists(floorplan_yaml)) {
    result.floor_plan = core::readMapServer(floorplan_yaml);
    result.map_agreement = core::compareMaps(*result.map, *result.floor_plan);
  }
}

// A 3D pipeline's trajectory against the true base pose of each 3D scan.
void SlamFeed::scoreTrajectory3d(RunResult& result) const {
  if (result.estimate.size() != truth3d_.size() || truth3d_.size() < 2) return;
  result.trajectory3d_errors = core::evaluateTrajectory3d(result.estimate, truth3d_);
  result.online3d_errors = core::evaluateTrajectory3d(online3d_, truth3d_);
}

// A 3D map against the world's surfaces, sampled only where the map lies (plus a margin, so
// that map points off the true surfaces still find them).
void SlamFeed::scoreMapCloud(RunResult& result, const SurfaceSampler& sample) const {
  result.map_cloud = pipeline_->mapCloud();
  if (result.map_cloud.empty() || !sample) return;
  Eigen::AlignedBox3d region;
  for (const Eigen::Vector3f& p : result.map_cloud) region.extend(p.cast<double>());
  const double margin = 1.0;  // m
  region.min().array() -= margin;
  region.max().array() += margin;
  std::vector<Eigen::Vector3f> truth_cloud;
  try {
    truth_cloud = sample(region);
  } catch (const std::invalid_argument&) {
    // A mesh in the world, or a map so far off that its box is too large to sample: the map
    // is left unscored (metrics.json has no slam.map_cloud; map_cloud_mean_max fails).
    return;
  }
  std::vector<Eigen::Vector3d> map, truth;
  map.reserve(result.map_cloud.size());
  truth.reserve(truth_cloud.size());
  for (const Eigen::Vector3f& p : result.map_cloud) map.push_back(p.cast<double>());
  for (const Eigen::Vector3f& p : truth_cloud) truth.push_back(p.cast<double>());
  if (!truth.empty()) result.map_cloud_distance = core::cloudToReferenceDistance(map, truth);
}

}  // namespace slamsim::harness
