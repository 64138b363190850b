#include "harness/ScenarioRunner.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>

#include "harness/DeliveryQueue.h"
#include "harness/FaultInjector.h"
#include "harness/FaultReport.h"
#include "harness/ProcessUsage.h"
#include "harness/RunReport.h"
#include "harness/SensorRecorder.h"
#include "harness/SensorRegistry.h"
#include "harness/SensorWiring.h"
#include "sensors_sim/WorldSurfaceSampler.h"
#include "sim/LockstepScheduler.h"
#include "sim/MecanumDrive.h"
#include "sim/Scene.h"
#include "slam_core/geometry/TrajectoryInterpolation.h"
#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/MapImage.h"
#include "slam_core/io/MapServerFormat.h"
#include "slam_core/io/PcdFile.h"
#include "slam_core/io/TumTrajectory.h"
#include "slam_core/odometry/WheelOdometry.h"
#include "slam_core/pipelines/PipelineRegistry.h"

#ifndef SLAMSIM_VERSION
#define SLAMSIM_VERSION "unknown"
#endif
#ifndef SLAMSIM_GIT_REVISION
#define SLAMSIM_GIT_REVISION "unknown"
#endif

namespace slamsim::harness {

namespace {

void evaluateExpectations(const ScenarioConfig& config, RunResult& result) {
  if (config.expect.route_end_error_max) {
    const double limit = *config.expect.route_end_error_max;
    result.expectations.push_back(
        {"route_end_error_max", result.route_end_error, limit, result.route_end_error <= limit});
  }
  if (config.expect.ate_rmse_max && result.trajectory_errors) {
    const double v = result.trajectory_errors->ate_rmse;
    result.expectations.push_back(
        {"ate_rmse_max", v, *config.expect.ate_rmse_max, v <= *config.expect.ate_rmse_max});
  }
  if (config.expect.map_iou_min && result.map_agreement) {
    const double v = result.map_agreement->iou;
    result.expectations.push_back(
        {"map_iou_min", v, *config.expect.map_iou_min, v >= *config.expect.map_iou_min});
  }
  if (config.expect.map_precision_min && result.map_agreement) {
    const double v = result.map_agreement->precision;
    result.expectations.push_back({"map_precision_min", v, *config.expect.map_precision_min,
                                   v >= *config.expect.map_precision_min});
  }
  if (config.expect.ate_3d_rmse_max && result.trajectory3d_errors) {
    const double v = result.trajectory3d_errors->ate_rmse;
    result.expectations.push_back({"ate_3d_rmse_max", v, *config.expect.ate_3d_rmse_max,
                                   v <= *config.expect.ate_3d_rmse_max});
  }
  if (config.expect.error_rate_max && result.trajectory3d_errors) {
    const double v = result.trajectory3d_errors->error_rate;
    result.expectations.push_back(
        {"error_rate_max", v, *config.expect.error_rate_max, v <= *config.expect.error_rate_max});
  }
  if (config.expect.map_cloud_mean_max) {
    // No map, or none that could be scored: the expectation fails rather than vanishing.
    const double v = result.map_cloud_distance ? result.map_cloud_distance->mean
                                               : std::numeric_limits<double>::infinity();
    result.expectations.push_back({"map_cloud_mean_max", v, *config.expect.map_cloud_mean_max,
                                   v <= *config.expect.map_cloud_mean_max});
  }
  if (config.expect.route_complete) {
    const bool wanted = *config.expect.route_complete;
    result.expectations.push_back({"route_complete", result.route_completed ? 1.0 : 0.0,
                                   wanted ? 1.0 : 0.0, result.route_completed == wanted});
  }
}

nlohmann::ordered_json errorsJson(const core::TrajectoryErrors& t) {
  return {{"poses", t.poses},
          {"ate_rmse_m", t.ate_rmse},
          {"ate_rmse_aligned_m", t.ate_rmse_aligned},
          {"ate_max_m", t.ate_max},
          {"ate_x_rmse_m", t.ate_x_rmse},
          {"ate_y_rmse_m", t.ate_y_rmse},
          {"yaw_rmse_rad", t.yaw_rmse},
          {"rpe_per_m", t.rpe_per_m},
          {"rpe_per_s_m", t.rpe_per_s},
          {"rpe_rot_per_s_rad", t.rpe_rot_per_s}};
}

nlohmann::ordered_json errors3dJson(const core::Trajectory3dErrors& t) {
  return {{"poses", t.poses},
          {"ate_rmse_m", t.ate_rmse},
          {"ate_rmse_aligned_m", t.ate_rmse_aligned},
          {"ate_max_m", t.ate_max},
          {"distance_m", t.distance},
          {"end_error_m", t.end_error},
          {"error_rate", t.error_rate},
          {"drift_per_100m_m", t.drift_per_100m}};
}

}  // namespace

bool RunResult::allExpectationsPassed() const {
  for (const ExpectationResult& e : expectations) {
    if (!e.passed) return false;
  }
  return true;
}

nlohmann::ordered_json RunResult::metricsJson() const {
  nlohmann::ordered_json j;
  j["sim_duration_s"] = sim_duration;
  j["physics_steps"] = physics_steps;
  j["route"] = {{"length_m", route_length},
                {"completed", route_completed},
                {"completion_time_s", route_completion_time},
                {"end_error_m", route_end_error}};
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const ExpectationResult& e : expectations) {
    list.push_back(
        {{"key", e.key}, {"value", e.value}, {"threshold", e.threshold}, {"passed", e.passed}});
  }
  nlohmann::ordered_json counts = nlohmann::ordered_json::object();
  for (const auto& [stream, n] : sensor_counts) counts[stream] = n;
  j["sensors"] = counts;
  if (trajectory_errors) {
    j["slam"] = errorsJson(*trajectory_errors);
    if (online_errors) j["slam"]["online"] = errorsJson(*online_errors);
    if (map_agreement) {
      j["slam"]["map"] = {{"precision", map_agreement->precision},
                          {"recall", map_agreement->recall},
                          {"iou", map_agreement->iou},
                          {"estimated_occupied_cells", map_agreement->estimated_occupied},
                          {"true_occupied_cells", map_agreement->true_occupied}};
    }
    if (trajectory3d_errors) {
      j["slam"]["3d"] = errors3dJson(*trajectory3d_errors);
      if (online3d_errors) j["slam"]["3d"]["online"] = errors3dJson(*online3d_errors);
    }
    if (map_cloud_distance) {
      j["slam"]["map_cloud"] = {{"points", map_cloud_distance->points},
                                {"mean_distance_m", map_cloud_distance->mean},
                                {"p95_distance_m", map_cloud_distance->p95}};
    }
    if (loop_closures) {
      j["slam"]["loop_closures"] = {{"accepted", loop_closures->accepted},
                                    {"true", loop_closures->true_closures},
                                    {"false", loop_closures->false_closures},
                                    {"precision", loop_closures->precision}};
    }
    nlohmann::ordered_json counters = nlohmann::ordered_json::object();
    for (const core::PipelineCounter& c : slam_counters) {
      if (!c.timing) counters[c.name] = c.value;
    }
    j["slam"]["pipeline"] = counters;
  }
  if (!faults.empty()) {
    nlohmann::ordered_json by_name = nlohmann::ordered_json::object();
    for (const FaultOutcome& f : faults) by_name[f.fault.name] = f.toJson();
    j["faults"] = by_name;
  }
  j["expectations"] = list;
  j["passed"] = allExpectationsPassed();
  j["timing"] = {{"wall_time_s", wall_time},
                 {"real_time_factor", wall_time > 0.0 ? sim_duration / wall_time : 0.0}};
  const ProcessUsage usage = ProcessUsage::now();
  j["timing"]["cpu_time_s"] = usage.cpu_time_s;
  j["timing"]["peak_rss_mb"] = usage.peak_rss_mb;
  for (const core::PipelineCounter& c : slam_counters) {
    if (c.timing) j["timing"]["slam_" + c.name] = c.value;
  }
  return j;
}

namespace {

// The true base pose at the instants SLAM estimates refer to: the first and the last beam of
// each scan. Estimates are scored at exactly these instants, interpolated between them only
// for a pipeline that stamps its poses elsewhere.
class ScanTruth {
 public:
  void add(double time, const core::Pose2& truth) { by_time_.emplace(time, truth); }
  void addScanStart(const core::Pose2& truth) { at_scan_start_.push_back(truth); }
  const std::vector<core::Pose2>& atScanStart() const { return at_scan_start_; }

  std::vector<core::PosePair> pair(const std::vector<core::PoseEstimate>& estimates) const {
    std::vector<core::PosePair> pairs;
    for (const core::PoseEstimate& e : estimates) {
      auto hi = by_time_.lower_bound(e.time - 1e-9);
      if (hi == by_time_.end()) continue;
      if (std::abs(hi->first - e.time) <= 1e-9 || hi == by_time_.begin()) {
        if (std::abs(hi->first - e.time) <= 1e-9) pairs.push_back({e.time, e.pose, hi->second});
        continue;
      }
      const auto lo = std::prev(hi);
      const double f = (e.time - lo->first) / (hi->first - lo->first);
      pairs.push_back({e.time, e.pose, core::interpolate(lo->second, hi->second, f)});
    }
    return pairs;
  }

 private:
  std::map<double, core::Pose2> by_time_;
  std::vector<core::Pose2> at_scan_start_;
};

// Spacing of the cloud sampled from the world's surfaces that 3D maps are scored against: a
// map point on a true surface lies at most spacing / sqrt(2) from the nearest sample.
constexpr double kTruthCloudSpacing = 0.05;

std::vector<core::StampedPose3> toStamped(const std::vector<core::PoseEstimate>& poses) {
  std::vector<core::StampedPose3> out;
  out.reserve(poses.size());
  for (const core::PoseEstimate& p : poses) out.push_back(core::toPose3(p.pose, p.time));
  return out;
}

// One scenario run: the simulation, its sensors and the SLAM pipeline wired to one lockstep
// clock. runScenario() calls the steps in order; each step is one concern.
class ScenarioRun : public SensorWiring {
 public:
  ScenarioRun(const ScenarioConfig& config, const RunOptions& options)
      : config_(config),
        options_(options),
        robot_(sim::RobotDescription::load(config.robot_yaml)),
        scene_(sim::Scene::create(config.world_xml, robot_, config.start, config.physics)),
        drive_(scene_),
        follower_(config.route, config.start),
        clock_(config.physics.dt),
        odometry_(robot_.kinematics(), config.start),
        faults_(config.faults, config.seed) {
    result_.route_length = follower_.length();
    if (!options.record_dir.empty()) {
      recorder_ = std::make_unique<SensorRecorder>(options.record_dir);
    }
  }

  void createPipeline() {
    if (config_.slam_pipeline == "none") return;
    const core::PipelineEntry& entry =
        core::PipelineRegistry::instance().find(config_.slam_pipeline);
    // The harness shares the start frame: the map's origin is the start pose.
    pipeline_ = entry.create(*config_.slam_settings, config_.start, config_.seed);
    needs_ = entry.needs;
    pipeline_->setStart3d(core::toIsometry(scene_.basePose(0.0)));
    if (config_.sensors.encoders) {
      pipeline_->addOdometry({0.0, odometry_.pose(), odometry_.velocity()});
    }
  }

  void addRouteFollower() {
    const double control_period = 1.0 / config_.control_rate;
    clock_.addController("route_follower", config_.control_rate, [this, control_period](double t) {
      drive_.command(follower_.update(scene_.basePose2(), control_period));
      if (follower_.finished() && result_.route_completion_time < 0.0) {
        result_.route_completion_time = t;
      }
    });
  }

  // Observers, in this registration order (it decides the order within one step): delayed
  // messages that arrive in this step, ground truth, then every enabled sensor by its lockstep
  // rank (encoders and wheel odometry, IMU, 2D lidar, 3D lidar, RGB-D, total station), each
  // attached by its registry entry.
  void addObservers() {
    if (config_.faults.hasTransportFaults()) {
      clock_.addObserver("delivery", physicsRate(), [this](double t) { delivery_.release(t); });
    }
    clock_.addObserver("ground_truth", config_.ground_truth_rate,
                       [this](double t) { result_.ground_truth.push_back(scene_.basePose(t)); });
    std::vector<const SensorEntry*> sensors;
    for (const SensorEntry& e : SensorRegistry::instance().entries()) sensors.push_back(&e);
    std::stable_sort(sensors.begin(), sensors.end(),
                     [](const SensorEntry* a, const SensorEntry* b) {
                       return a->lockstep_rank < b->lockstep_rank;
                     });
    for (const SensorEntry* e : sensors) e->attach(config_.sensors, *this);
  }

  void simulate() {
    const auto wall_start = std::chrono::steady_clock::now();
    const std::int64_t total_steps = clock_.stepsFor(config_.duration);
    const std::int64_t steps_per_report = std::max<std::int64_t>(1, clock_.stepsFor(1.0));
    for (std::int64_t done = 0; done < total_steps; done += steps_per_report) {
      clock_.run(std::min(steps_per_report, total_steps - done), [this] { scene_.step(); });
      if (options_.progress) {
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
        options_.progress(clock_.time(), config_.duration, wall);
      }
    }
    for (const auto& fn : at_end_) fn();
    if (recorder_) recorder_->close();
  }

  // The pipeline's final answers, scored against the ground truth of the same instants.
  void finishSlam() {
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
    result_.loop_closures =
        core::labelLoopClosures(pipeline_->loopClosures(), truth_.atScanStart());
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
  void scoreTrajectory3d() {
    if (result_.estimate.size() != truth3d_.size() || truth3d_.size() < 2) return;
    result_.trajectory3d_errors = core::evaluateTrajectory3d(result_.estimate, truth3d_);
    result_.online3d_errors = core::evaluateTrajectory3d(online3d_, truth3d_);
  }

  // A 3D map against the world's surfaces, sampled only where the map lies (plus a margin,
  // so that map points off the true surfaces still find them).
  void scoreMapCloud() {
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
      // A mesh in the world, or a map so far off that its box is too large to sample: the
      // map is left unscored (metrics.json has no slam.map_cloud; map_cloud_mean_max fails).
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
  void assessFaults() {
    const bool slam = pipeline_ != nullptr;
    result_.faults =
        harness::assessFaults(config_.faults, faults_.affected(), slam ? &final_pairs_ : nullptr,
                              slam ? &online_pairs_ : nullptr);
  }

  RunResult scoreRoute() {
    result_.physics_steps = clock_.stepCount();
    result_.sim_duration = clock_.time();
    result_.route_completed = follower_.finished();
    const core::Pose2 end = scene_.basePose2();
    result_.route_end_error =
        std::hypot(end.x - follower_.goal().x(), end.y - follower_.goal().y());
    return std::move(result_);
  }

  // SensorWiring: what the sensors' registry entries see of this run.
  sim::Scene& scene() override { return scene_; }
  // Built on first use, after the robot has settled, so the static scene sees the world as
  // the sensors will.
  const sensors::RayCaster& rays() override {
    if (!rays_) {
      rays_ = std::make_unique<sensors::RayCaster>(scene_.model(), scene_.data(), 1,
                                                   config_.sensors.raycaster);
    }
    return *rays_;
  }
  std::uint64_t seed() const override { return config_.seed; }
  double physicsRate() const override { return 1.0 / config_.physics.dt; }
  void observe(const std::string& name, double rate, std::function<void(double)> fn) override {
    clock_.addObserver(name, rate, std::move(fn));
  }
  void count(const std::string& stream) override { ++result_.sensor_counts[stream]; }
  void setCount(const std::string& stream, std::int64_t value) override {
    result_.sensor_counts[stream] = value;
  }
  void atEnd(std::function<void()> fn) override { at_end_.push_back(std::move(fn)); }
  SensorRecorder* recorder() override { return recorder_.get(); }
  FaultInjector& faults() override { return faults_; }

  void wheelEncoders(double time, const core::WheelEncoderSample& sample) override {
    odometry_.update(sample);
    if (recorder_) recorder_->odometry(time, odometry_.pose(), odometry_.velocity());
    if (!pipeline_) return;
    const core::OdometryReading reading{sample.time, odometry_.pose(), odometry_.velocity()};
    deliver(FaultStream::kEncoders, time, [this, reading] { pipeline_->addOdometry(reading); });
  }
  void imu(const core::ImuSample& sample) override {
    if (!pipeline_) return;
    deliver(FaultStream::kImu, sample.time, [this, sample] { pipeline_->addImu(sample); });
  }
  // The scan's ground truth is that of the step that measured its first beam.
  void scanStarts() override { truth_at_scan_start_ = scene_.basePose2(); }
  void scanCompleted(const core::LidarScan& scan, const core::Pose2& laser_in_base) override {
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
  void cloudCompleted(const core::PointCloud& cloud,
                      const Eigen::Isometry3d& sensor_in_base) override {
    if (!pipeline_ || !needs_.lidar3d) return;
    const core::StampedPose3 estimate = pipeline_->addCloud(cloud, sensor_in_base);
    core::StampedPose3 truth = scene_.basePose(estimate.time);
    truth3d_.push_back(truth);
    online3d_.push_back(estimate);
    truth_.add(estimate.time, scene_.basePose2());
    online_.push_back({estimate.time, core::toPose2(estimate)});
  }
  core::Pose2 truthAtScanStart() const override { return truth_at_scan_start_; }

 private:
  const ScenarioConfig& config_;
  const RunOptions& options_;
  sim::RobotDescription robot_;
  sim::Scene scene_;
  sim::MecanumDrive drive_;
  sim::RouteFollower follower_;
  sim::LockstepScheduler clock_;
  core::WheelOdometry odometry_;
  std::unique_ptr<SensorRecorder> recorder_;
  std::unique_ptr<sensors::RayCaster> rays_;
  std::unique_ptr<core::SlamPipeline> pipeline_;
  core::PipelineInputs needs_;
  std::vector<core::PoseEstimate> online_;
  std::vector<core::StampedPose3> online3d_;
  std::vector<core::StampedPose3> truth3d_;
  FaultInjector faults_;
  DeliveryQueue delivery_;
  ScanTruth truth_;
  std::vector<core::PosePair> final_pairs_;
  std::vector<core::PosePair> online_pairs_;
  RunResult result_;

  // Hands a message sent at `now` to the pipeline when the transport faults let it arrive.
  void deliver(FaultStream stream, double now, std::function<void()> to_pipeline) {
    const std::optional<double> arrival = faults_.arrival(stream, now);
    if (arrival) delivery_.send(now, *arrival, std::move(to_pipeline));
  }

  core::Pose2 truth_at_scan_start_;
  std::vector<std::function<void()>> at_end_;
};

}  // namespace

RunResult runScenario(const ScenarioConfig& config, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  ScenarioRun run(config, options);
  run.createPipeline();
  run.addRouteFollower();
  run.addObservers();
  run.simulate();
  run.finishSlam();
  run.assessFaults();
  RunResult result = run.scoreRoute();
  evaluateExpectations(config, result);
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

nlohmann::ordered_json versionsJson() {
  return {{"slamsim", SLAMSIM_VERSION},
          {"git", SLAMSIM_GIT_REVISION},
          {"mujoco", mj_version()},
          {"compiler", __VERSION__}};
}

nlohmann::ordered_json runJson(const ScenarioConfig& config) {
  nlohmann::ordered_json j;
  j["scenario"] = config.source;
  j["seed"] = config.seed;
  j["config"] = config.toJson();
  j["versions"] = versionsJson();
  return j;
}

void writeRunOutputs(const std::string& dir, const ScenarioConfig& config,
                     const RunResult& result) {
  core::writeTum(dir + "/gt.tum", result.ground_truth);
  const nlohmann::ordered_json run = runJson(config);
  core::writeFileAtomically(dir + "/run.json", run.dump(2) + "\n");
  const nlohmann::ordered_json metrics = result.metricsJson();
  core::writeFileAtomically(dir + "/metrics.json", metrics.dump(2) + "\n");
  if (!result.estimate.empty()) {
    core::writeTum(dir + "/estimate.tum", result.estimate);
    core::writeTum(dir + "/estimate_online.tum", result.estimate_online);
  }
  if (!result.map_cloud.empty()) {
    core::writeFileAtomically(dir + "/map.pcd", core::encodePcdPoints(result.map_cloud));
  }
  for (const core::PipelineFile& f : result.slam_files) {
    core::writeFileAtomically(dir + "/" + f.name, f.content);
  }
  std::string overlay;
  if (result.map) {
    core::writeMapServer(dir + "/map", *result.map);
    core::writeFileAtomically(dir + "/map.png", core::encodeMapPng(*result.map));
    if (result.floor_plan) {
      overlay = core::encodeOverlayPng(*result.map, *result.floor_plan);
      core::writeFileAtomically(dir + "/overlay.png", overlay);
    }
  }
  RunReportInput report{
      config.name, result.ground_truth, result.estimate, result.estimate_online, overlay, metrics,
      run};
  report.metrics.erase("timing");  // the page stays the same bytes for the same run
  core::writeFileAtomically(dir + "/report.html", runReportHtml(report));
}

}  // namespace slamsim::harness
