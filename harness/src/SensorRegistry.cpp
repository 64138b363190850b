#include "harness/SensorRegistry.h"

#include <memory>

#include "sensors_sim/ImuSensor.h"
#include "sensors_sim/Lidar2dSensor.h"
#include "sensors_sim/Lidar3dSensor.h"
#include "sensors_sim/RgbdCamera.h"
#include "sensors_sim/SiteFrame.h"
#include "sensors_sim/Survey.h"
#include "sensors_sim/TotalStationSensor.h"
#include "sensors_sim/WheelEncoderSensor.h"

namespace slamsim::harness {
namespace {

using config::ConfigNode;

void attachEncoders(const sensors::WheelEncoderConfig& c, SensorWiring& run) {
  auto encoders = std::make_shared<sensors::WheelEncoderSensor>(c, run.scene(), run.seed());
  run.observe("encoders", c.rate, [encoders, &run](double t) {
    core::WheelEncoderSample sample = encoders->sample(t);
    run.faults().encoders(sample);
    if (run.recorder()) run.recorder()->encoders(sample);
    run.wheelEncoders(t, sample);
    run.count("encoder_samples");
  });
}

void attachImu(const sensors::ImuConfig& c, SensorWiring& run) {
  auto imu = std::make_shared<sensors::ImuSensor>(c, run.scene(), run.seed());
  run.observe("imu", c.rate, [imu, &run](double t) {
    core::ImuSample sample = imu->sample(t);
    run.faults().imu(sample);
    run.imu(sample);
    run.count("imu_samples");
    if (run.recorder()) run.recorder()->imu(sample);
  });
}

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
    run.scanCompleted(*scan, mount);
    if (run.recorder()) run.recorder()->laser(*scan, mount, run.truthAtScanStart());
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
    if (run.recorder()) run.recorder()->lidar3d(*cloud);
    run.cloudCompleted(*cloud, mount);
  });
}

void attachRgbd(const sensors::RgbdConfig& c, SensorWiring& run) {
  auto camera = std::make_shared<sensors::RgbdCamera>(c, run.scene(), run.seed(), run.rays());
  run.observe("rgbd", c.rate, [camera, &run](double t) {
    const core::RgbdFrame frame = camera->capture(t);
    run.count("rgbd_frames");
    if (run.recorder()) run.recorder()->rgbd(frame);
  });
}

// The total station also needs the world's survey and, when one is named, its station.
SensorEntry totalStationEntry() {
  SensorEntry entry = makeSensorEntry<sensors::TotalStationConfig>(
      "total_station", &SensorsConfig::total_station, 6,
      [](const sensors::TotalStationConfig&, SensorWiring&) {});
  entry.attach = [](const SensorsConfig& enabled, SensorWiring& run) {
    if (!enabled.total_station) return;
    const auto survey =
        std::make_shared<sensors::Survey>(sensors::Survey::load(enabled.survey_yaml));
    auto station = std::make_shared<sensors::TotalStationSensor>(
        *enabled.total_station, *survey, run.scene(), run.seed(), run.rays());
    run.observe("total_station", run.physicsRate(), [station, survey, &run](double t) {
      for (core::TotalStationObservation o : station->update(t)) {
        if (!run.faults().totalStation(o, survey->station(o.station)->position)) continue;
        run.count(o.target == "prism" ? "total_station_prism" : "total_station_control_points");
        if (run.recorder()) run.recorder()->totalStation(o);
        if (o.target == "prism") run.totalStation(o, survey->station(o.station)->position);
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
      out.total_station = value;
      out.survey_yaml = survey;
    }
  };
  return entry;
}

SensorRegistry makeRegistry() {
  SensorRegistry r;
  // One line per sensor: its key under `sensors:` and where SensorsConfig keeps it.
  // One entry per sensor: its key under `sensors:`, where SensorsConfig keeps it, its place in
  // a lockstep step, and how it takes part in a run.
  r.add(makeSensorEntry<sensors::Lidar2dConfig>("lidar2d", &SensorsConfig::lidar2d, 3,
                                                attachLidar2d));
  r.add(makeSensorEntry<sensors::Lidar3dConfig>("lidar3d", &SensorsConfig::lidar3d, 4,
                                                attachLidar3d));
  r.add(makeSensorEntry<sensors::RgbdConfig>("rgbd", &SensorsConfig::rgbd, 5, attachRgbd));
  r.add(makeSensorEntry<sensors::ImuConfig>("imu", &SensorsConfig::imu, 2, attachImu));
  r.add(makeSensorEntry<sensors::WheelEncoderConfig>("encoders", &SensorsConfig::encoders, 1,
                                                     attachEncoders));
  r.add(totalStationEntry());
  return r;
}

}  // namespace

const SensorRegistry& SensorRegistry::instance() {
  static const SensorRegistry registry = makeRegistry();
  return registry;
}

}  // namespace slamsim::harness
