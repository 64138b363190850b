#include "harness/LiveRun.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "harness/FaultReport.h"
#include "harness/SensorRegistry.h"
#include "sensors_sim/SiteFrame.h"
#include "sensors_sim/WorldSurfaceSampler.h"
#include "slam_core/geometry/StampedPose3.h"
#include "slam_core/geometry/TrajectoryInterpolation.h"
#include "slam_core/io/MapServerFormat.h"
#include "slam_core/pipelines/PipelineRegistry.h"

namespace slamsim::harness {

namespace {

// Spacing of the cloud sampled from the world's surfaces that 3D maps are scored against: a
// map point on a true surface lies at most spacing / sqrt(2) from the nearest sample.
constexpr double kTruthCloudSpacing = 0.05;

std::vector<core::StampedPose3> toStamped(const std::vector<core::PoseEstimate>& poses) {
  std::vector<core::StampedPose3> out;
  out.reserve(poses.size());
  for (const core::PoseEstimate& p : poses) out.push_back(core::toPose3(p.pose, p.time));
  return out;
}

bool sameTwist(const core::Twist2& a, const core::Twist2& b) {
  return a.vx == b.vx && a.vy == b.vy && a.wz == b.wz;
}

}  // namespace

LiveRun::LiveRun(const ScenarioConfig& config, const RunOptions& options)
    : config_(config),
      options_(options),
      wall_start_(std::chrono::steady_clock::now()),
      robot_(sim::RobotDescription::load(config.robot_yaml)),
      scene_(sim::Scene::create(config.world_xml, robot_, config.start, config.physics)),
      drive_(scene_),
      commands_(config.drive),
      clock_(config.physics.dt),
      odometry_(robot_.kinematics(), config.start),
      faults_(config.faults, config.seed) {
  if (!config.route.waypoints.empty()) {
    follower_ = std::make_unique<sim::RouteFollower>(config.route, config.start);
    result_.route_length = follower_->length();
  }
  if (!options.record_dir.empty()) {
    recorder_ = std::make_unique<SensorRecorder>(options.record_dir);
  }
  total_steps_ = clock_.stepsFor(config.duration);
  createPipeline();
  addDrive();
  addObservers();
}

LiveRun::~LiveRun() = default;

double LiveRun::wallTime() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
}

void LiveRun::createPipeline() {
  if (config_.slam_pipeline == "none") return;
  const core::PipelineEntry& entry = core::PipelineRegistry::instance().find(config_.slam_pipeline);
  // The harness shares the start frame: the map's origin is the start pose.
  pipeline_ = entry.create(*config_.slam_settings, config_.start, config_.seed);
  needs_ = entry.needs;
  pipeline_->setStart3d(core::toIsometry(scene_.basePose(0.0)));
  if (config_.sensors.encoders) {
    pipeline_->addOdometry({0.0, odometry_.pose(), odometry_.velocity()});
  }
}

void LiveRun::addDrive() {
  const double control_period = 1.0 / config_.control_rate;
  clock_.addController("drive", config_.control_rate, [this, control_period](double t) {
    drive_.command(driveTwist(t, control_period));
    if (follower_ && follower_->finished() && result_.route_completion_time < 0.0) {
      result_.route_completion_time = t;
    }
  });
}

core::Twist2 LiveRun::driveTwist(double time, double control_period) {
  const bool commanded =
      !commands_.commands().empty() && commands_.commands().front().time <= time + 5e-7;
  if (!manual_twist_ && !commanded) {
    // The route follower, or a scenario whose commands have not started: standing still.
    return follower_ ? follower_->update(scene_.basePose2(), control_period) : core::Twist2{};
  }
  const core::Twist2 twist = manual_twist_ ? *manual_twist_ : commands_.at(time);
  if (drive_log_.empty() || !sameTwist(drive_log_.back().twist, twist)) {
    drive_log_.push_back({time, twist});
  }
  return twist;
}

// Observers, in this registration order (it decides the order within one step): delayed
// messages that arrive in this step, ground truth, then every enabled sensor by its lockstep
// rank (encoders and wheel odometry, IMU, 2D lidar, 3D lidar, RGB-D, total station), each
// attached by its registry entry.
void LiveRun::addObservers() {
  if (config_.faults.hasTransportFaults()) {
    clock_.addObserver("delivery", physicsRate(), [this](double t) { delivery_.release(t); });
  }
  clock_.addObserver("ground_truth", config_.ground_truth_rate,
                     [this](double t) { result_.ground_truth.push_back(scene_.basePose(t)); });
  std::vector<const SensorEntry*> sensors;
  for (const SensorEntry& e : SensorRegistry::instance().entries()) sensors.push_back(&e);
  std::stable_sort(sensors.begin(), sensors.end(), [](const SensorEntry* a, const SensorEntry* b) {
    return a->lockstep_rank < b->lockstep_rank;
  });
  for (const SensorEntry* e : sensors) e->attach(config_.sensors, *this);
}

void LiveRun::advance(std::int64_t steps) {
  if (finished_) throw std::logic_error("LiveRun::advance after finish");
  const std::int64_t n = std::min(steps, total_steps_ - clock_.stepCount());
  if (n > 0) clock_.run(n, [this] { scene_.step(); });
}

RunResult LiveRun::finish() {
  if (finished_) throw std::logic_error("LiveRun::finish called twice");
  finished_ = true;
  for (const auto& fn : at_end_) fn();
  if (recorder_) recorder_->close();
  finishSlam();
  assessFaults();
  scoreRoute();
  result_.wall_time = wallTime();
  return std::move(result_);
}

// The pipeline's final answers, scored against the ground truth of the same instants.
void LiveRun::finishSlam() {
  if (!pipeline_) return;
  pipeline_->finish();
  const std::vector<core::PoseEstimate> final_poses = pipeline_->trajectory();
  result_.estimate = pipeline_->trajectory3d();
  result_.estimate_online = needs_.lidar3d ? online3d_ : toStamped(online_);
  final_pairs_ = truth_.pair(final_poses);
  online_pairs_ = truth_.pair(online_);
  result_.trajectory_errors = core::evaluateTrajectory(final_pairs_);
  result_.online_errors = core::evaluateTrajectory(online_pairs_);
  result_.slam_counters = pipeline_->counters();
  result_.slam_files = pipeline_->files();
  result_.loop_closures = core::labelLoopClosures(pipeline_->loopClosures(), truth_.atScanStart());
  if (needs_.lidar3d) {
    scoreTrajectory3d();
    scoreMapCloud();
  }
  core::OccupancyRaster map = pipeline_->map();
  if (map.width() == 0) return;  // a pipeline with a 3D map only
  result_.map = std::move(map);
  if (sim::fileExists(config_.floorplan_yaml)) {
    result_.floor_plan = core::readMapServer(config_.floorplan_yaml);
    result_.map_agreement = core::compareMaps(*result_.map, *result_.floor_plan);
  }
}

// A 3D pipeline's trajectory against the true base pose of each 3D scan.
void LiveRun::scoreTrajectory3d() {
  if (result_.estimate.size() != truth3d_.size() || truth3d_.size() < 2) return;
  result_.trajectory3d_errors = core::evaluateTrajectory3d(result_.estimate, truth3d_);
  result_.online3d_errors = core::evaluateTrajectory3d(online3d_, truth3d_);
}

// A 3D map against the world's surfaces, sampled only where the map lies (plus a margin, so
// that map points off the true surfaces still find them).
void LiveRun::scoreMapCloud() {
  result_.map_cloud = pipeline_->mapCloud();
  if (result_.map_cloud.empty()) return;
  Eigen::AlignedBox3d region;
  for (const Eigen::Vector3f& p : result_.map_cloud) region.extend(p.cast<double>());
  const double margin = 1.0;  // m
  region.min().array() -= margin;
  region.max().array() += margin;
  sensors::SurfaceSampling sampling;
  sampling.spacing = kTruthCloudSpacing;
  sampling.region = region;
  std::vector<Eigen::Vector3f> truth_cloud;
  try {
    truth_cloud = sensors::sampleWorldSurfaces(scene_.model(), scene_.data(), sampling);
  } catch (const std::invalid_argument&) {
    // A mesh in the world, or a map so far off that its box is too large to sample: the map
    // is left unscored (metrics.json has no slam.map_cloud; map_cloud_mean_max fails).
    return;
  }
  std::vector<Eigen::Vector3d> map, truth;
  map.reserve(result_.map_cloud.size());
  truth.reserve(truth_cloud.size());
  for (const Eigen::Vector3f& p : result_.map_cloud) map.push_back(p.cast<double>());
  for (const Eigen::Vector3f& p : truth_cloud) truth.push_back(p.cast<double>());
  if (!truth.empty()) result_.map_cloud_distance = core::cloudToReferenceDistance(map, truth);
}

// Each fault's count of affected messages and the error before, during and after it.
void LiveRun::assessFaults() {
  const bool slam = pipeline_ != nullptr;
  result_.faults =
      harness::assessFaults(config_.faults, faults_.affected(), slam ? &final_pairs_ : nullptr,
                            slam ? &online_pairs_ : nullptr);
}

void LiveRun::scoreRoute() {
  result_.physics_steps = clock_.stepCount();
  result_.sim_duration = clock_.time();
  result_.drive_commands = static_cast<std::int64_t>(config_.drive.size());
  if (!follower_) return;
  result_.route_completed = follower_->finished();
  const core::Pose2 end = scene_.basePose2();
  result_.route_end_error =
      std::hypot(end.x - follower_->goal().x(), end.y - follower_->goal().y());
}

// Built on first use, after the robot has settled, so the static scene sees the world as the
// sensors will.
const sensors::RayCaster& LiveRun::rays() {
  if (!rays_) {
    rays_ = std::make_unique<sensors::RayCaster>(scene_.model(), scene_.data(), 1,
                                                 config_.sensors.raycaster);
  }
  return *rays_;
}

void LiveRun::wheelEncoders(double time, const core::WheelEncoderSample& sample) {
  odometry_.update(sample);
  if (recorder_) recorder_->odometry(time, odometry_.pose(), odometry_.velocity());
  if (!pipeline_) return;
  const core::OdometryReading reading{sample.time, odometry_.pose(), odometry_.velocity()};
  deliver(FaultStream::kEncoders, time, [this, reading] { pipeline_->addOdometry(reading); });
}

void LiveRun::imu(const core::ImuSample& sample) {
  if (!pipeline_) return;
  deliver(FaultStream::kImu, sample.time, [this, sample] { pipeline_->addImu(sample); });
}

// The scan's ground truth is that of the step that measured its first beam.
void LiveRun::scanCompleted(const core::LidarScan& scan, const core::Pose2& laser_in_base) {
  if (options_.live_view && config_.sensors.lidar2d) {
    const sensors::SiteFrame site =
        sensors::SiteFrame::of(scene_.data(), scene_.mountSite(config_.sensors.lidar2d->mount));
    live_.scan = scan;
    live_.laser_in_world.linear() = site.rotation;
    live_.laser_in_world.translation() = site.position;
  }
  if (!pipeline_ || !needs_.lidar2d) return;
  const double end = scan.time + (scan.beam_time.empty() ? 0.0 : scan.beam_time.back());
  truth_.add(scan.time, truth_at_scan_start_);
  truth_.add(end, scene_.basePose2());
  deliver(FaultStream::kLidar2d, end, [this, scan, laser_in_base, truth = truth_at_scan_start_] {
    truth_.addScanStart(truth);  // loop closures name scans by the index the pipeline saw
    online_.push_back(pipeline_->addScan(scan, laser_in_base));
  });
}

// A 3D scan is scored against the true pose of the step that cast its last rays.
void LiveRun::cloudCompleted(const core::PointCloud& cloud,
                             const Eigen::Isometry3d& sensor_in_base) {
  if (options_.live_view) {
    live_.cloud = cloud;
    live_.lidar3d_in_world = core::toIsometry(scene_.basePose(0.0)) * sensor_in_base;
  }
  if (!pipeline_ || !needs_.lidar3d) return;
  const core::StampedPose3 estimate = pipeline_->addCloud(cloud, sensor_in_base);
  core::StampedPose3 truth = scene_.basePose(estimate.time);
  truth3d_.push_back(truth);
  online3d_.push_back(estimate);
  truth_.add(estimate.time, scene_.basePose2());
  online_.push_back({estimate.time, core::toPose2(estimate)});
}

void LiveRun::totalStation(const core::TotalStationObservation& o,
                           const Eigen::Vector3d& station_position) {
  if (!options_.live_view) return;
  live_.prism = o;
  live_.station_position = station_position;
}

void LiveRun::deliver(FaultStream stream, double now, std::function<void()> to_pipeline) {
  const std::optional<double> arrival = faults_.arrival(stream, now);
  if (arrival) delivery_.send(now, *arrival, std::move(to_pipeline));
}

}  // namespace slamsim::harness
