#include "slam_core/pipelines/PipelineRegistry.h"

#include "slam_core/pipelines/EkfOdometryPipeline.h"
#include "slam_core/pipelines/GmappingPipeline.h"
#include "slam_core/pipelines/GraphSlamPipeline.h"
#include "slam_core/pipelines/LidarOdometry3dPipeline.h"
#include "slam_core/pipelines/LidarOdometryPipeline.h"
#include "slam_core/pipelines/TsmPipeline.h"

namespace slamsim::core {
namespace {

PipelineRegistry makeRegistry() {
  PipelineRegistry r;
  // One line per pipeline: name, what it is, the messages it needs and those it also uses, how
  // it is built.
  r.add(makePipelineEntry<LidarOdometrySettings>(
      "lidar_odom", "scan-to-local-map ICP, predicted by wheel odometry when present",
      {{MessageKind::kLidar2d}, {MessageKind::kOdometry}},
      [](const LidarOdometrySettings& s, const Pose2& origin, std::uint64_t) {
        return std::make_unique<LidarOdometryPipeline>(s, origin);
      }));
  r.add(makePipelineEntry<EkfLeSettings>(
      "ekf_le", "EKF of wheel odometry and scan matches",
      {{MessageKind::kOdometry, MessageKind::kLidar2d}, {}},
      [](const EkfLeSettings& s, const Pose2& origin, std::uint64_t) {
        EkfOdometrySettings settings;
        settings.odometry = s.odometry;
        return std::make_unique<EkfOdometryPipeline>(settings, origin);
      }));
  r.add(makePipelineEntry<EkfLeiSettings>(
      "ekf_lei", "EKF of IMU, wheel odometry and scan matches",
      {{MessageKind::kOdometry, MessageKind::kImu, MessageKind::kLidar2d}, {}},
      [](const EkfLeiSettings& s, const Pose2& origin, std::uint64_t) {
        EkfOdometrySettings settings;
        settings.use_imu = true;
        settings.imu = s.imu_noise;
        settings.odometry = s.odometry;
        return std::make_unique<EkfOdometryPipeline>(settings, origin);
      }));
  r.add(makePipelineEntry<GraphSlamSettings>(
      "graph", "pose graph of scan-matched keyframes with loop closure (Ceres)",
      {{MessageKind::kLidar2d}, {MessageKind::kOdometry}},
      [](const GraphSlamSettings& s, const Pose2& origin, std::uint64_t) {
        return std::make_unique<GraphSlamPipeline>(s, origin);
      }));
  r.add(makePipelineEntry<GmappingSettings>(
      "gmapping",
      "Rao-Blackwellized particle filter with the improved proposal, selective resampling",
      {{MessageKind::kOdometry, MessageKind::kLidar2d}, {}},
      [](const GmappingSettings& s, const Pose2& origin, std::uint64_t seed) {
        return std::make_unique<GmappingPipeline>(s, origin, seed);
      }));
  r.add(makePipelineEntry<GmappingImprovedSettings>(
      "gmapping_improved", "gmapping with selective resampling and KLD-sampling alternated",
      {{MessageKind::kOdometry, MessageKind::kLidar2d}, {}},
      [](const GmappingImprovedSettings& s, const Pose2& origin, std::uint64_t seed) {
        GmappingSettings settings = s.gmapping;
        settings.filter.scheme = s.kld.schedule;
        settings.filter.kld = s.kld.kld;
        if (settings.filter.kld.max_particles == 0) {
          settings.filter.kld.max_particles = settings.filter.particles;
        }
        return std::make_unique<GmappingPipeline>(settings, origin, seed);
      }));
  r.add(makePipelineEntry<LidarOdometry3dSettings>(
      "lidar_odom_3d", "3D scan-to-local-map ICP on a voxel hash map, KISS-ICP style",
      {{MessageKind::kLidar3d}, {MessageKind::kOdometry}},
      [](const LidarOdometry3dSettings& s, const Pose2& origin, std::uint64_t) {
        return std::make_unique<LidarOdometry3dPipeline>(s, origin);
      }));
  r.add(makePipelineEntry<TsmSettings>(
      "tsm", "3D lidar odometry and total-station prism positions in an SE(3) pose graph (Ceres)",
      {{MessageKind::kLidar3d, MessageKind::kTotalStation},
       {MessageKind::kOdometry, MessageKind::kImu}},
      [](const TsmSettings& s, const Pose2& origin, std::uint64_t) {
        return std::make_unique<TsmPipeline>(s, origin);
      }));
  return r;
}

}  // namespace

const PipelineRegistry& PipelineRegistry::instance() {
  static const PipelineRegistry registry = makeRegistry();
  return registry;
}

}  // namespace slamsim::core
