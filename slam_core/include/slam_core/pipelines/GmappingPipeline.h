#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "config/ConfigNode.h"
#include "slam_core/pipelines/OdometryBufferingPipeline.h"
#include "slam_core/rbpf/ParticleConvergence.h"
#include "slam_core/rbpf/RbpfFilter.h"

namespace slamsim::core {

// When the particle cloud counts as converged (slam.convergence): both weighted spreads at or
// below their thresholds for `hold` seconds.
struct ConvergenceSettings {
  double position = 0.03;  // m
  double heading = 0.02;   // rad
  double hold = 1.0;       // s

  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    f("position", position, Range::positive());
    f("heading", heading, Range::positive());
    f("hold", hold, Range::nonNegative());
  }
};

// Which pose a scan's online estimate reports (slam.online_pose).
enum class OnlinePose {
  // The particle with the largest accumulated weight, as GMapping and its ROS node publish.
  kBestParticle,
  // The weighted mean of all particles: the posterior mean, which does not jump when the best
  // particle changes from one lineage to another before a loop is closed.
  kWeightedMean,
};

// The `gmapping` pipeline's settings. Keys named like the ROS gmapping node's parameters where
// it has one (same meaning and default); the rest are this project's.
struct GmappingSettings {
  RbpfFilterSettings filter;
  double linear_update = 1.0;      // m travelled before a scan is processed
  double angular_update = 0.5;     // rad turned, likewise
  double temporal_update = -1.0;   // s since the last processed scan (negative: off)
  double max_usable_range = 80.0;  // m, beams are cut here (free space only beyond)
  double max_range = 80.0;         // m, beams at or beyond are no returns
  ConvergenceSettings convergence;
  double snapshot_every = 0.0;  // s between particles_*.png snapshots (0: first, converged, last)
  OnlinePose online_pose = OnlinePose::kBestParticle;

  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    RbpfFilterSettings& s = filter;
    f("particles", s.particles, Range::closed(1, 100000));
    f("linearUpdate", linear_update, Range::nonNegative());
    f("angularUpdate", angular_update, Range::nonNegative());
    f("temporalUpdate", temporal_update, Range::any());
    f("resampleThreshold", s.resample_threshold, Range::closed(0.0, 1.0));
    f("maxUrange", max_usable_range, Range::positive());
    f("maxRange", max_range, Range::positive());
    f("delta", s.resolution, Range::closed(0.005, 1.0));
    f("sigma", s.matcher.sigma, Range::positive());
    f("kernelSize", s.matcher.kernel_size, Range::closed(0, 10));
    f("lstep", s.matcher.lstep, Range::positive());
    f("astep", s.matcher.astep, Range::positive());
    f("iterations", s.matcher.iterations, Range::closed(0, 50));
    f("lsigma", s.matcher.lsigma, Range::positive());
    f("ogain", s.ogain, Range::positive());
    f("lskip", s.matcher.lskip, Range::closed(0, 100));
    f("minimumScore", s.matcher.minimum_score, Range::nonNegative());
    f("occ_thresh", s.matcher.occ_thresh, Range::closed(0.0, 1.0));
    f("srr", s.motion.srr, Range::nonNegative());
    f("srt", s.motion.srt, Range::nonNegative());
    f("str", s.motion.str, Range::nonNegative());
    f("stt", s.motion.stt, Range::nonNegative());
    f("llsamplerange", s.linear_sample_range, Range::nonNegative());
    f("llsamplestep", s.linear_sample_step, Range::positive());
    f("lasamplerange", s.angular_sample_range, Range::nonNegative());
    f("lasamplestep", s.angular_sample_step, Range::positive());
    f("initial_sigma_xy", s.initial_sigma_xy, Range::nonNegative());
    f("initial_sigma_theta", s.initial_sigma_theta, Range::nonNegative());
    f.section("convergence", convergence);
    f("snapshot_every", snapshot_every, Range::nonNegative());
    f.choice("online_pose", online_pose,
             std::vector<std::pair<std::string, OnlinePose>>{
                 {"best_particle", OnlinePose::kBestParticle},
                 {"weighted_mean", OnlinePose::kWeightedMean}});
  }
};

// KLD-sampling's keys (slam.kld) of `gmapping_improved`. The filter starts with `particles`;
// KLD-sampling then keeps between min_particles and max_particles (0: `particles`).
struct KldFields {
  KldSettings kld;
  ResamplingScheme schedule = ResamplingScheme::kSelectiveWithKld;

  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    f("epsilon", kld.epsilon, Range::positive());
    f("delta", kld.delta, Range::closed(1e-9, 0.5));
    f("bin_xy", kld.bin_xy, Range::positive());
    f("bin_theta", kld.bin_theta, Range::positive());
    f("min_particles", kld.min_particles, Range::closed(1, 100000));
    f("max_particles", kld.max_particles, Range::closed(0, 100000));
    f.choice("schedule", schedule,
             std::vector<std::pair<std::string, ResamplingScheme>>{
                 {"on_selective", ResamplingScheme::kSelectiveWithKld},
                 {"alternate", ResamplingScheme::kAlternatingKld}});
    f.choice(
        "quantile", kld.wilson_hilferty,
        std::vector<std::pair<std::string, bool>>{{"exact", false}, {"wilson_hilferty", true}});
  }
};

struct GmappingImprovedSettings {
  GmappingSettings gmapping;
  KldFields kld;

  template <class Fields>
  void fields(Fields& f) {
    gmapping.fields(f);
    f.section("kld", kld);
  }
};

// `gmapping` and `gmapping_improved`: a Rao-Blackwellized particle filter (RbpfFilter) run on
// the scans taken after the robot moved linearUpdate or turned angularUpdate, as the ROS node
// does. Outputs follow the best particle (the largest accumulated weight):
//   online pose: its pose at a processed scan, or that pose moved on by the odometry since
//   (with online_pose: weighted_mean, the weighted mean of all particles moved on likewise);
//   trajectory: its path, each scan between two processed ones placed by the odometry from
//   both ends and blended by time; map: its map.
// files(): particles.csv (one row per processed scan: particle count, N_eff, spreads,
// resampling) and particles_*.png snapshots.
class GmappingPipeline : public OdometryBufferingPipeline {
 public:
  GmappingPipeline(const GmappingSettings& settings, const Pose2& origin, std::uint64_t seed);

  std::vector<PoseEstimate> trajectory() const override;
  OccupancyRaster map() const override;
  std::vector<PipelineCounter> counters() const override;
  std::vector<PipelineFile> files() const override;
  std::vector<Pose2> particlePoses() const override;

 protected:
  OnlineEstimate consume(const ScanMessage& message) override;

 private:
  bool due(double time, const Pose2& odometry);
  void process(const LidarScan& scan, const Pose2& laser_in_base, const Pose2& odometry,
               const std::optional<Twist2>& velocity);
  PipelineFile snapshotFile(const std::string& label, double elapsed) const;
  Pose2 onlinePose(const Pose2& moved_since_processed) const;

  GmappingSettings settings_;
  RbpfFilter filter_;
  ConvergenceDetector convergence_;
  std::vector<double> scan_times_;
  std::vector<Pose2> scan_odometry_;  // the odometry pose at each scan
  std::vector<PoseEstimate> online_;
  std::optional<Pose2> last_processed_odometry_;
  std::optional<Pose2> last_scan_odometry_;
  double last_processed_time_ = 0.0;
  double linear_since_ = 0.0, angular_since_ = 0.0;
  std::vector<RbpfUpdateRecord> records_;
  size_t map_bytes_peak_ = 0;
  double next_snapshot_ = 0.0;
  bool converged_snapshot_taken_ = false;
  std::vector<PipelineFile> snapshots_;
};

}  // namespace slamsim::core
