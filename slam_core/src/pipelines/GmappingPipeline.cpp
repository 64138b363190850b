#include "slam_core/pipelines/GmappingPipeline.h"

#include <algorithm>
#include <cmath>

#include "slam_core/io/FormatRow.h"
#include "slam_core/rbpf/ParticleSnapshot.h"

namespace slamsim::core {
namespace {

// Blends two estimates of one pose: weight t on `b`, 1 - t on `a`.
Pose2 blend(const Pose2& a, const Pose2& b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y),
          normalizeAngle(a.yaw + t * normalizeAngle(b.yaw - a.yaw))};
}

}  // namespace

GmappingPipeline::GmappingPipeline(const GmappingSettings& settings, const Pose2& origin,
                                   std::uint64_t seed)
    : settings_(settings),
      filter_(settings.filter, origin, seed),
      convergence_(settings.convergence.position, settings.convergence.heading,
                   settings.convergence.hold) {}

bool GmappingPipeline::due(double time, const Pose2& odometry) {
  if (last_scan_odometry_) {
    // Summed per scan, as GMapping does: turning back and forth counts.
    const Pose2 step = last_scan_odometry_->between(odometry);
    linear_since_ += std::hypot(step.x, step.y);
    angular_since_ += std::fabs(step.yaw);
  }
  last_scan_odometry_ = odometry;
  if (!last_processed_odometry_) return true;
  return linear_since_ >= settings_.linear_update || angular_since_ >= settings_.angular_update ||
         (settings_.temporal_update >= 0.0 &&
          time - last_processed_time_ >= settings_.temporal_update);
}

std::vector<Pose2> GmappingPipeline::particlePoses() const {
  std::vector<Pose2> poses;
  poses.reserve(filter_.particles().size());
  for (const RbpfParticle& p : filter_.particles()) poses.push_back(p.pose);
  return poses;
}

OnlineEstimate GmappingPipeline::consume(const ScanMessage& message) {
  const LidarScan& scan = message.scan;
  const Pose2& laser_in_base = message.laser_in_base;
  // The odometry of the scan's first beam, the instant its points are de-skewed to.
  const std::optional<OdometryReading> reading = odometryAtOrBefore(scan.time);
  const Pose2 odometry =
      reading ? reading->pose : (last_scan_odometry_ ? *last_scan_odometry_ : Pose2{});
  scan_times_.push_back(scan.time);
  scan_odometry_.push_back(odometry);
  if (due(scan.time, odometry)) {
    process(scan, laser_in_base, odometry, reading ? reading->velocity : std::nullopt);
  }
  online_.push_back({scan.time, onlinePose(last_processed_odometry_->between(odometry))});
  return online_.back();
}

Pose2 GmappingPipeline::onlinePose(const Pose2& moved_since_processed) const {
  if (settings_.online_pose == OnlinePose::kBestParticle) {
    return filter_.particles()[filter_.bestIndex()].pose.compose(moved_since_processed);
  }
  std::vector<Pose2> moved;
  moved.reserve(filter_.particles().size());
  for (const RbpfParticle& p : filter_.particles()) {
    moved.push_back(p.pose.compose(moved_since_processed));
  }
  return weightedMeanPose(moved, filter_.normalisedWeights());
}

void GmappingPipeline::process(const LidarScan& scan, const Pose2& laser_in_base,
                               const Pose2& odometry, const std::optional<Twist2>& velocity) {
  const RbpfScan prepared =
      RbpfScan::prepare(scan, laser_in_base, settings_.max_usable_range, settings_.max_range,
                        settings_.filter.resolution, velocity);
  const Pose2 increment =
      last_processed_odometry_ ? last_processed_odometry_->between(odometry) : Pose2{};
  const RbpfUpdateRecord record =
      filter_.update(prepared, increment, scan.time, scan_times_.size() - 1);
  records_.push_back(record);
  last_processed_odometry_ = odometry;
  last_processed_time_ = scan.time;
  linear_since_ = angular_since_ = 0.0;
  map_bytes_peak_ = std::max(map_bytes_peak_, filter_.mapBytes());

  const double elapsed = scan.time - scan_times_.front();
  convergence_.add(elapsed, record.spread);
  if (records_.size() == 1) snapshots_.push_back(snapshotFile("initial", elapsed));
  if (convergence_.convergedAt() && !converged_snapshot_taken_) {
    converged_snapshot_taken_ = true;
    snapshots_.push_back(snapshotFile("converged", elapsed));
  }
  if (settings_.snapshot_every > 0.0 && elapsed >= next_snapshot_) {
    snapshots_.push_back(snapshotFile(formatRow("t%07.1f", elapsed), elapsed));
    next_snapshot_ =
        (std::floor(elapsed / settings_.snapshot_every) + 1) * settings_.snapshot_every;
  }
}

PipelineFile GmappingPipeline::snapshotFile(const std::string& label, double elapsed) const {
  std::vector<Pose2> poses;
  for (const RbpfParticle& p : filter_.particles()) poses.push_back(p.pose);
  const RbpfUpdateRecord& last = records_.back();
  const std::string caption =
      formatRow("%s: t = %.2f s, %zu particles, spread %.3f m / %.3f rad", label.c_str(), elapsed,
                poses.size(), last.spread.position, last.spread.heading);
  return {"particles_" + label + ".png",
          encodeParticleSnapshotPng(map(), poses, filter_.bestIndex(), caption)};
}

std::vector<PoseEstimate> GmappingPipeline::trajectory() const {
  std::vector<const RbpfPathNode*> nodes;
  for (const RbpfPathNode* n = filter_.particles()[filter_.bestIndex()].path.get(); n;
       n = n->parent.get()) {
    nodes.push_back(n);
  }
  std::reverse(nodes.begin(), nodes.end());
  std::vector<PoseEstimate> out;
  out.reserve(scan_times_.size());
  size_t a = 0;  // the last node at or before scan i
  for (size_t i = 0; i < scan_times_.size(); ++i) {
    while (a + 1 < nodes.size() && nodes[a + 1]->scan <= i) ++a;
    const RbpfPathNode& from = *nodes[a];
    const Pose2 forward = from.pose.compose(scan_odometry_[from.scan].between(scan_odometry_[i]));
    Pose2 pose = forward;
    if (from.scan != i && a + 1 < nodes.size()) {
      const RbpfPathNode& to = *nodes[a + 1];
      const Pose2 backward = to.pose.compose(scan_odometry_[to.scan].between(scan_odometry_[i]));
      const double span = scan_times_[to.scan] - scan_times_[from.scan];
      const double t = span > 0.0 ? (scan_times_[i] - scan_times_[from.scan]) / span : 0.0;
      pose = blend(forward, backward, t);
    }
    out.push_back({scan_times_[i], pose});
  }
  return out;
}

OccupancyRaster GmappingPipeline::map() const {
  return filter_.particles()[filter_.bestIndex()].map.toRaster(settings_.filter.matcher.occ_thresh);
}

std::vector<PipelineCounter> GmappingPipeline::counters() const {
  double particles = 0.0, effective = 0.0, failed = 0.0, kld = 0.0;
  for (const RbpfUpdateRecord& r : records_) {
    particles += r.particles;
    effective += r.effective;
    failed += r.failed_matches;
    kld += r.resampling == "kld";
  }
  const double n = std::max<size_t>(1, records_.size());
  std::vector<PipelineCounter> out = {
      {"updates", static_cast<double>(records_.size())},
      {"resamplings", static_cast<double>(filter_.resamplings())},
      {"kld_resamplings", kld},
      {"particles_mean", particles / n},
      {"particles_final", static_cast<double>(filter_.particles().size())},
      {"effective_mean", effective / n},
      {"failed_matches", failed},
      {"map_memory_peak_mb", static_cast<double>(map_bytes_peak_) / (1024.0 * 1024.0)},
      {"converged", convergence_.convergedAt() ? 1.0 : 0.0},
  };
  if (convergence_.convergedAt())
    out.push_back({"convergence_time_s", *convergence_.convergedAt()});
  return out;
}

std::vector<PipelineFile> GmappingPipeline::files() const {
  std::string csv =
      "time_s,particles,effective,spread_position_m,spread_heading_rad,resampling,"
      "particles_after,failed_matches\n";
  const double t0 = scan_times_.empty() ? 0.0 : scan_times_.front();
  for (const RbpfUpdateRecord& r : records_) {
    csv += formatRow("%.6f,%zu,%.6g,%.6g,%.6g,%s,%zu,%zu\n", r.time - t0, r.particles, r.effective,
                     r.spread.position, r.spread.heading, r.resampling.c_str(), r.particles_after,
                     r.failed_matches);
  }
  std::vector<PipelineFile> out = {{"particles.csv", csv}};
  out.insert(out.end(), snapshots_.begin(), snapshots_.end());
  // The last state, drawn when the run asks for its files.
  if (!records_.empty()) out.push_back(snapshotFile("final", records_.back().time - t0));
  return out;
}

}  // namespace slamsim::core
