#include "harness/scenario/SensorRegistry.h"

#include <memory>

#include "harness/recording/SensorRecords.h"
#include "sensors_sim/ImuSensor.h"
#include "sensors_sim/Lidar2dSensor.h"
#include "sensors_sim/Lidar3dSensor.h"
#include "sensors_sim/RgbdCamera.h"
#include "sensors_sim/SiteFrame.h"
#include "sensors_sim/Survey.h"
#include "sensors_sim/TotalStationSensor.h"
#include "sensors_sim/WheelEncoderSensor.h"
#include "sim/ResourceLocator.h"
#include "slam_core/odometry/WheelOdometry.h"

namespace slamsim::harness {
namespace {

using config::ConfigNode;

// The encoders' ticks are integrated into the wheel odometry the SLAM side receives, from the
// start pose on. Encoder faults act on the ticks, odometry faults on the odometry computed from
// them, which the recording's log.clf carries as a robot's log would.
void attachEncoders(const sensors::WheelEncoderConfig& c, SensorWiring& run) {
  auto encoders = std::make_shared<sensors::WheelEncoderSensor>(c, run.scene(), run.seed());
  auto odometry = std::make_shared<core::WheelOdometry>(run.robot().kinematics(), run.start());
  run.startMessage(core::OdometryReading{0.0, odometry->pose(), odometry->velocity()});
  run.observe("encoders", c.rate, [encoders, odometry, &run](double t) {
    core::WheelEncoderSample sample = encoders->sample(t);
    run.faults().encoders(sample);
    if (run.recorder()) recordEncoders(*run.recorder(), sample);
    odometry->update(sample);
    core::OdometryReading reading{sample.time, odometry->pose(), odometry->velocity()};
    run.faults().odometry(reading);
    if (run.recorder()) {
      run.recorder()->carmen().odometry(t, reading.pose, reading.velocity.value_or(core::Twist2{}));
    }
    run.publish(std::move(reading), {}, t);
    run.count("encoder_samples");
  });
}

void attachImu(const sensors::ImuConfig& c, SensorWiring& run) {
  auto imu = std::make_shared<sensors::ImuSensor>(c, run.scene(), run.seed());
  run.observe("imu", c.rate, [imu, &run](double t) {
    core::ImuSample sample = imu->sample(t);
    run.faults().imu(sample);
    run.publish(sample, {}, sample.time);
    run.count("imu_samples");
    if (run.recorder()) recordImu(*run.recorder(), sample);
  });
}

// A scan is complete, and sent, when its last beam was measured.
void attachLidar2d(const sensors::Lidar2dConfig& c, SensorWiring& run) {
  auto lidar = std::make_shared<sensors::Lidar2dSensor>(c, run.scene(), run.seed(), run.rays());
  const core::Pose2 mount = sensors::mountInBase(run.scene(), c.mount);
  if (run.recorder()) run.recorder()->startLaser(mount, 1.0 / c.rate);
  run.observe("lidar2d", lidar->updateRate(run.physicsRate()), [lidar, mount, &run](double t) {
    if (lidar->scanStartsBy(t)) run.scanStarts();
    std::optional<core::LidarScan> scan = lidar->update(t);
    if (!scan) return;
    run.faults().lidarScan(*scan);
    run.count("lidar2d_scans");
    const double end = scan->time + (scan->beam_time.empty() ? 0.0 : scan->beam_time.back());
    const MessageTruth truth = run.scanCompleted(scan->time, end);
    if (run.recorder()) recordLaser(*run.recorder(), *scan, mount, *truth.base2d);
    run.publish(core::ScanMessage{std::move(*scan), mount}, truth, end);
  });
}

void attachLidar3d(const sensors::Lidar3dConfig& c, SensorWiring& run) {
  auto lidar = std::make_shared<sensors::Lidar3dSensor>(c, run.scene(), run.seed(), run.rays());
  const Eigen::Isometry3d mount = sensors::mountInBase3d(run.scene(), c.mount);
  run.observe("lidar3d", run.physicsRate(), [lidar, mount, &run](double t) {
    std::optional<core::PointCloud> cloud = lidar->update(t);
    if (!cloud) return;
    run.faults().lidarCloud(*cloud);
    run.count("lidar3d_scans");
    if (run.recorder()) recordLidar3d(*run.recorder(), *cloud);
    run.publish(core::CloudMessage{std::move(*cloud), mount}, run.truthNow(), t);
  });
}

void attachRgbd(const sensors::RgbdConfig& c, SensorWiring& run) {
  auto camera = std::make_shared<sensors::RgbdCamera>(c, run.scene(), run.seed(), run.rays());
  run.observe("rgbd", c.rate, [camera, &run](double t) {
    core::RgbdFrame frame = camera->capture(t);
    run.count("rgbd_frames");
    if (run.recorder()) recordRgbd(*run.recorder(), frame);
    run.publish(std::move(frame), {}, t);
  });
}

// The total station also needs the world's survey and, when one is named, its station.
SensorEntry totalStationEntry() {
  SensorEntry entry = makeSensorEntry<sensors::TotalStationConfig>(
      "total_station", 6, [](const sensors::TotalStationConfig&, SensorWiring&) {});
  entry.attach = [name = entry.name](const SensorsConfig& enabled, SensorWiring& run) {
    const auto* config = enabled.find<sensors::TotalStationConfig>(name);
    if (config == nullptr) return;
    const auto survey =
        std::make_shared<sensors::Survey>(sensors::Survey::load(enabled.survey_yaml));
    auto station = std::make_shared<sensors::TotalStationSensor>(*config, *survey, run.scene(),
                                                                 run.seed(), run.rays());
    run.observe("total_station", run.physicsRate(), [station, survey, &run](double t) {
      for (core::TotalStationObservation o : station->update(t)) {
        const Eigen::Vector3d station_position = survey->station(o.station)->position;
        if (!run.faults().totalStation(o, station_position)) continue;
        run.count(o.target == "prism" ? "total_station_prism" : "total_station_control_points");
        if (run.recorder()) recordTotalStation(*run.recorder(), o);
        run.publish(core::TotalStationMessage{std::move(o), station_position}, {}, t);
      }
    });
    run.atEnd([station, &run] { run.setCount("total_station_prism_lost", station->lost()); });
  };
  entry.read = [name = entry.name](const ConfigNode& section, const SensorReadContext& context,
                                   SensorsConfig& out) {
    const ConfigNode node = section.child(name);
    const bool enabled = node.getBool("enabled", true);
    const auto value = readSensorConfig<sensors::TotalStationConfig>(node, context.physics_rate);
    const std::string survey = context.world_dir + "/survey.yaml";
    if (!sim::fileExists(survey)) {
      section.fail(name, "world '" + context.world + "' has no survey.yaml for a total station");
    }
    const sensors::Survey parsed = sensors::Survey::load(survey);
    for (const std::string& s : sensors::stationNames(value.station)) {
      if (parsed.station(s) == nullptr) node.fail("station", "no station '" + s + "' in " + survey);
    }
    if (parsed.stations.empty()) section.fail(name, survey + " lists no station");
    if (enabled) {
      out.enable(name, value);
      out.survey_yaml = survey;
    }
  };
  return entry;
}

// What a sensor contributes to a run beyond its config.
SensorEntry contributing(SensorEntry entry, std::optional<core::MessageKind> message,
                         bool pipeline_input, std::vector<FaultType> faults,
                         std::vector<std::string> recorded) {
  entry.message = message;
  entry.pipeline_input = pipeline_input;
  entry.faults = std::move(faults);
  entry.recorded = std::move(recorded);
  return entry;
}

SensorRegistry makeRegistry() {
  using core::MessageKind;
  SensorRegistry r;
  // One entry per sensor: its key under `sensors:`, where SensorsConfig keeps it, its place in
  // a lockstep step, how it takes part in a run; then the message it sends the SLAM side,
  // whether a pipeline may consume it, the sensor faults that act on it and what its
  // recording holds.
  r.add(contributing(makeSensorEntry<sensors::Lidar2dConfig>("lidar2d", 3, attachLidar2d),
                     MessageKind::kLidar2d, true, {FaultType::kLidarBlackout},
                     {"log.clf", "laser_beam_times.csv"}));
  r.add(contributing(makeSensorEntry<sensors::Lidar3dConfig>("lidar3d", 4, attachLidar3d),
                     MessageKind::kLidar3d, true, {FaultType::kLidarBlackout},
                     {"lidar3d/", "lidar3d.csv"}));
  // No pipeline reads RGB-D frames yet: they are recorded, not handed on.
  r.add(contributing(makeSensorEntry<sensors::RgbdConfig>("rgbd", 5, attachRgbd),
                     MessageKind::kRgbd, false, {}, {"depth/", "rgb/", "rgbd.csv"}));
  r.add(contributing(makeSensorEntry<sensors::ImuConfig>("imu", 2, attachImu), MessageKind::kImu,
                     true, {FaultType::kImuSpikes, FaultType::kImuSaturation}, {"imu.csv"}));
  r.add(contributing(makeSensorEntry<sensors::WheelEncoderConfig>("encoders", 1, attachEncoders),
                     MessageKind::kOdometry, true,
                     {FaultType::kEncoderSlip, FaultType::kEncoderStuck, FaultType::kOdometryStall,
                      FaultType::kOdometrySpike},
                     {"encoders.csv", "log.clf"}));
  r.add(contributing(totalStationEntry(), MessageKind::kTotalStation, true,
                     {FaultType::kTotalStationOutliers, FaultType::kTotalStationOcclusion},
                     {"total_station.csv"}));
  return r;
}

}  // namespace

const SensorRegistry& SensorRegistry::instance() {
  static const SensorRegistry registry = makeRegistry();
  return registry;
}

const SensorEntry* SensorRegistry::emitterOf(core::MessageKind kind) const {
  for (const SensorEntry& e : entries()) {
    if (e.pipeline_input && e.message == kind) return &e;
  }
  return nullptr;
}

core::MessageKinds SensorRegistry::pipelineInputs(const SensorsConfig& sensors) const {
  core::MessageKinds kinds;
  for (const SensorEntry& e : entries()) {
    if (e.pipeline_input && e.message && e.enabled(sensors)) kinds.add(*e.message);
  }
  return kinds;
}

std::vector<FaultTarget> SensorRegistry::faultTargets(const SensorsConfig& sensors) const {
  std::vector<FaultTarget> targets;
  for (const SensorEntry& e : entries()) {
    FaultTarget t;
    t.sensor = e.name;
    t.enabled = e.enabled(sensors);
    t.faults = e.faults;
    if (e.pipeline_input) t.stream = e.message;
    targets.push_back(t);
  }
  return targets;
}

}  // namespace slamsim::harness
