#include "harness/run/LiveRun.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "harness/faults/FaultReport.h"
#include "harness/scenario/SensorRegistry.h"
#include "sensors_sim/Lidar2dSensor.h"
#include "sensors_sim/SiteFrame.h"
#include "slam_core/geometry/StampedPose3.h"

namespace slamsim::harness {

namespace {

bool sameTwist(const core::Twist2& a, const core::Twist2& b) {
  return a.vx == b.vx && a.vy == b.vy && a.wz == b.wz;
}

}  // namespace

LiveRun::LiveRun(const ScenarioConfig& config, const RunOptions& options)
    : config_(config),
      options_(options),
      wall_start_(std::chrono::steady_clock::now()),
      robot_(sim::RobotDescription::load(config.robot_yaml)),
      scene_(sim::Scene::create(config.world_xml, robot_, config.start, config.physics,
                                config.obstacles.active)),
      drive_(scene_),
      commands_(config.drive),
      clock_(config.physics.dt),
      passed_on_(SensorRegistry::instance().pipelineInputs(config.sensors)),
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

// The pipeline (if any) behind the SLAM feed, which is recorded when the run records.
void LiveRun::createPipeline() {
  std::unique_ptr<core::SlamPipeline> pipeline;
  core::PipelineInputs inputs;
  if (config_.slam) {
    // The harness shares the start frame: the map's origin is the start pose.
    pipeline = config_.slam->entry->create(*config_.slam->settings, config_.start, config_.seed);
    pipeline->setDrive(robot_.drive());
    inputs = config_.slam->entry->inputs;
  }
  if (recorder_) {
    input_log_ = std::make_unique<SlamInputLogWriter>(options_.record_dir + "/slam_inputs.bin");
  }
  feed_ = std::make_unique<SlamFeed>(std::move(pipeline), inputs, input_log_.get());
  feed_->start3d(core::toIsometry(scene_.basePose(0.0)));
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
  // The obstacles stand where they are at the time the step's state is seen (t_{k+1}).
  if (n > 0) {
    clock_.run(n, [this] {
      scene_.placeObstacles(clock_.timeOfStep(clock_.stepCount() + 1));
      scene_.step();
    });
  }
}

RunResult LiveRun::finish() {
  if (finished_) throw std::logic_error("LiveRun::finish called twice");
  finished_ = true;
  for (const auto& fn : at_end_) fn();
  if (recorder_) recorder_->close();
  if (input_log_) input_log_->close();
  feed_->finish(result_, config_.floorplan_yaml, [this](const Eigen::AlignedBox3d& region) {
    return referenceSurfaces(scene_.model(), scene_.data(), region);
  });
  assessFaults();
  scoreRoute();
  result_.wall_time = wallTime();
  return std::move(result_);
}

// Each fault's count of affected messages and the error before, during and after it.
void LiveRun::assessFaults() {
  const bool slam = feed_->pipeline() != nullptr;
  result_.faults = harness::assessFaults(config_.faults, faults_.affected(), faults_.largestJumps(),
                                         slam ? &feed_->finalPairs() : nullptr,
                                         slam ? &feed_->onlinePairs() : nullptr);
}

void LiveRun::scoreRoute() {
  result_.physics_steps = clock_.stepCount();
  result_.sim_duration = clock_.time();
  result_.drive_commands = static_cast<std::int64_t>(config_.drive.size());
  result_.has_route = follower_ != nullptr;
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

void LiveRun::startMessage(core::SlamMessage message) {
  if (passed_on_.contains(core::kindOf(message))) feed_->message(message, {});
}

// Every message goes through the transport faults to the SLAM feed, pipeline or not, so that a
// recording holds what any pipeline could have been handed.
void LiveRun::publish(core::SlamMessage message, const MessageTruth& truth, double sent) {
  const core::MessageKind kind = core::kindOf(message);
  if (!passed_on_.contains(kind)) return;
  if (options_.live_view) show(message);
  const std::optional<double> arrival = faults_.arrival(kind, sent);
  if (!arrival) return;
  delivery_.send(sent, *arrival,
                 [this, message = std::move(message), truth] { feed_->message(message, truth); });
}

// The scan's ground truth is that of the steps that measured its first and its last beam.
MessageTruth LiveRun::scanCompleted(double start, double end) {
  feed_->scanTruth(start, truth_at_scan_start_, end, scene_.basePose2());
  MessageTruth truth;
  truth.base2d = truth_at_scan_start_;
  return truth;
}

MessageTruth LiveRun::truthNow() const {
  MessageTruth truth;
  truth.base2d = scene_.basePose2();
  truth.base3d = scene_.basePose(clock_.time());
  return truth;
}

void LiveRun::show(const core::SlamMessage& message) {
  if (const auto* m = std::get_if<core::ScanMessage>(&message)) {
    const auto* lidar = config_.sensors.find<sensors::Lidar2dConfig>("lidar2d");
    if (lidar == nullptr) return;
    const sensors::SiteFrame site =
        sensors::SiteFrame::of(scene_.data(), scene_.mountSite(lidar->mount));
    live_.scan = m->scan;
    live_.laser_in_world.linear() = site.rotation;
    live_.laser_in_world.translation() = site.position;
  } else if (const auto* m = std::get_if<core::CloudMessage>(&message)) {
    live_.cloud = m->cloud;
    live_.lidar3d_in_world = core::toIsometry(scene_.basePose(0.0)) * m->sensor_in_base;
  } else if (const auto* m = std::get_if<core::TotalStationMessage>(&message)) {
    if (m->observation.target != "prism") return;
    live_.prism = m->observation;
    live_.station_position = m->station_position;
  }
}

}  // namespace slamsim::harness
