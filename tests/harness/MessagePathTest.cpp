// The one message path of a run: a pipeline is handed exactly the kinds its entry declares, the
// total station's observations reach the SLAM side, and transport faults act on any stream a
// pipeline may consume.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "TestPaths.h"
#include "harness/run/LiveRun.h"
#include "harness/run/ScenarioRunner.h"
#include "harness/scenario/ScenarioConfig.h"
#include "harness/scenario/SensorRegistry.h"
#include "slam_core/pipelines/PipelineRegistry.h"

namespace slamsim::harness {
namespace {

const sim::ResourceLocator kResources(test::sourceDir());

// Counts every message it is handed, by kind, and the total-station targets it sees.
struct CountingPipeline : core::SlamPipeline {
  std::map<core::MessageKind, int>* counts;
  std::map<std::string, int>* targets;
  std::vector<core::OdometryReading>* odometry;

  core::OnlineEstimate consume(const core::OdometryReading& reading) override {
    ++(*counts)[core::MessageKind::kOdometry];
    odometry->push_back(reading);
    return {};
  }
  core::OnlineEstimate consume(const core::ImuSample&) override {
    ++(*counts)[core::MessageKind::kImu];
    return {};
  }
  core::OnlineEstimate consume(const core::ScanMessage& m) override {
    ++(*counts)[core::MessageKind::kLidar2d];
    poses.push_back({m.scan.time, {}});
    return poses.back();
  }
  core::OnlineEstimate consume(const core::TotalStationMessage& m) override {
    ++(*counts)[core::MessageKind::kTotalStation];
    ++(*targets)[m.observation.target];
    EXPECT_GT((m.observation.position - m.station_position).norm(), 0.1);
    return {};
  }
  std::vector<core::PoseEstimate> trajectory() const override { return poses; }
  core::OccupancyRaster map() const override { return {}; }

  std::vector<core::PoseEstimate> poses;
};

struct Counted {
  std::map<core::MessageKind, int> kinds;
  std::map<std::string, int> targets;
  std::vector<core::OdometryReading> odometry;
  RunResult result;
};

// Three seconds of the living room with the total station, through a pipeline that declares
// `inputs`; recorded into `record_dir` when one is given.
Counted runWith(const core::PipelineInputs& inputs, const std::vector<std::string>& overrides,
                const std::string& record_dir = "") {
  Counted counted;
  core::PipelineEntry entry;
  entry.name = "counting";
  entry.inputs = inputs;
  entry.create = [&counted](const core::PipelineSettings&, const core::Pose2&, std::uint64_t) {
    auto p = std::make_unique<CountingPipeline>();
    p->counts = &counted.kinds;
    p->targets = &counted.targets;
    p->odometry = &counted.odometry;
    return p;
  };
  std::vector<std::string> set = {"duration=3", "faults={}", "expect={}"};
  set.insert(set.end(), overrides.begin(), overrides.end());
  ScenarioConfig config =
      loadScenario(test::sourceDir() + "/scenarios/living_room_faults.yaml", set, kResources);
  config.slam = SlamChoice{&entry, config.slam->settings};
  RunOptions options;
  options.record_dir = record_dir;
  LiveRun run(config, options);
  while (!run.reachedEnd()) run.advance(500);
  counted.result = run.finish();
  return counted;
}

using K = core::MessageKind;

TEST(MessagePathTest, APipelineIsHandedTheKindsItDeclaresOnly) {
  const Counted scans_only = runWith({{K::kLidar2d}, {}}, {});
  EXPECT_EQ(scans_only.kinds.size(), 1u);
  EXPECT_EQ(scans_only.kinds.at(K::kLidar2d), scans_only.result.sensor_counts.at("lidar2d_scans"));
  const Counted all = runWith({{K::kLidar2d}, {K::kOdometry, K::kImu, K::kTotalStation}}, {});
  // The encoders' samples and the odometry's origin at t = 0.
  EXPECT_EQ(all.kinds.at(K::kOdometry), all.result.sensor_counts.at("encoder_samples") + 1);
  EXPECT_EQ(all.kinds.at(K::kImu), all.result.sensor_counts.at("imu_samples"));
}

TEST(MessagePathTest, TotalStationObservationsReachAPipelineThatTakesThem) {
  const Counted c = runWith({{K::kLidar2d, K::kTotalStation}, {}}, {});
  const int prism = static_cast<int>(c.result.sensor_counts.at("total_station_prism"));
  EXPECT_GT(prism, 20);  // 10 Hz for 3 s, less the lost ones
  EXPECT_EQ(c.targets.at("prism"), prism);
  EXPECT_EQ(c.kinds.at(K::kTotalStation),
            prism + c.result.sensor_counts.at("total_station_control_points"));
}

TEST(MessagePathTest, TransportFaultsActOnTheTotalStationStream) {
  const std::vector<std::string> drop = {"faults.gone.type=drop", "faults.gone.start=1",
                                         "faults.gone.end=2", "faults.gone.stream=total_station",
                                         "faults.gone.probability=1"};
  const Counted quiet = runWith({{K::kLidar2d, K::kTotalStation}, {}}, {});
  const Counted dropped = runWith({{K::kLidar2d, K::kTotalStation}, {}}, drop);
  // A second of a 10 Hz prism track is gone; the sensor still measured it.
  EXPECT_EQ(dropped.result.sensor_counts.at("total_station_prism"),
            quiet.result.sensor_counts.at("total_station_prism"));
  EXPECT_NEAR(quiet.targets.at("prism") - dropped.targets.at("prism"), 10, 1);
  EXPECT_EQ(dropped.kinds.at(K::kLidar2d), quiet.kinds.at(K::kLidar2d));
  ASSERT_EQ(dropped.result.faults.size(), 1u);
}

// Each kind a pipeline may consume comes from one sensor; the camera's frames are recorded only.
TEST(MessagePathTest, EveryConsumableKindHasOneSensorAndFaultTypesOneOwner) {
  const SensorRegistry& registry = SensorRegistry::instance();
  for (K kind : core::allMessageKinds()) {
    int emitters = 0;
    for (const SensorEntry& e : registry.entries()) {
      if (e.pipeline_input && e.message == kind) ++emitters;
    }
    EXPECT_LE(emitters, 1) << core::messageKindName(kind);
    if (kind != K::kRgbd) {
      EXPECT_NE(registry.emitterOf(kind), nullptr) << core::messageKindName(kind);
    }
  }
  EXPECT_EQ(registry.emitterOf(K::kRgbd), nullptr);  // recorded, not yet handed on
  EXPECT_EQ(registry.emitterOf(K::kTotalStation)->name, "total_station");
  // Each sensor fault acts on the sensors that declare it: one, or the two lidars a blackout
  // chooses between.
  std::map<FaultType, int> owners;
  for (const SensorEntry& e : registry.entries()) {
    for (FaultType t : e.faults) ++owners[t];
  }
  for (FaultType t :
       {FaultType::kImuSpikes, FaultType::kImuSaturation, FaultType::kEncoderSlip,
        FaultType::kEncoderStuck, FaultType::kTotalStationOutliers,
        FaultType::kTotalStationOcclusion, FaultType::kOdometryStall, FaultType::kOdometrySpike}) {
    EXPECT_EQ(owners[t], 1) << static_cast<int>(t);
  }
  // Odometry faults change OdometryReading messages, so their sensor must send them.
  const SensorEntry* odometry = registry.emitterOf(K::kOdometry);
  for (FaultType t : {FaultType::kOdometryStall, FaultType::kOdometrySpike}) {
    EXPECT_NE(std::find(odometry->faults.begin(), odometry->faults.end(), t),
              odometry->faults.end());
  }
  EXPECT_EQ(owners[FaultType::kLidarBlackout], 2);
  EXPECT_EQ(owners.count(FaultType::kDelay) + owners.count(FaultType::kDrop), 0u);
}

// The odometry readings a recording's SLAM input log holds.
struct OdometryOfLog : SlamInputSink {
  std::vector<core::OdometryReading> readings;
  void start3d(const Eigen::Isometry3d&) override {}
  void scanTruth(double, const core::Pose2&, double, const core::Pose2&) override {}
  void message(const core::SlamMessage& m, const MessageTruth&) override {
    if (const auto* o = std::get_if<core::OdometryReading>(&m)) readings.push_back(*o);
  }
};

bool samePose(const core::Pose2& a, const core::Pose2& b) {
  return a.x == b.x && a.y == b.y && a.yaw == b.yaw;
}

// An odometry stall reaches the pipeline as the encoders' sensor sends it: the reading before
// it repeated with new stamps, then the true reading; and the recording replays exactly that.
TEST(MessagePathTest, OdometryFaultsReachThePipelineAndTheRecording) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "slamsim_message_path_odometry_stall";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const Counted c = runWith(
      {{K::kLidar2d}, {K::kOdometry}},
      {"faults.frozen.type=odometry_stall", "faults.frozen.start=1", "faults.frozen.end=1.01",
       "faults.frozen.probability=1", "faults.frozen.messages=10"},
      dir.string());
  // The origin at t = 0, then the 50 Hz readings: the one at 0.98 s is index 50.
  ASSERT_GT(c.odometry.size(), 62u);
  const core::OdometryReading& before = c.odometry[50];
  ASSERT_NEAR(before.time, 0.98, 1e-9);
  for (size_t i = 51; i <= 60; ++i) {
    EXPECT_TRUE(samePose(c.odometry[i].pose, before.pose)) << i;
    EXPECT_GT(c.odometry[i].time, c.odometry[i - 1].time) << i;
  }
  EXPECT_FALSE(samePose(c.odometry[61].pose, before.pose));  // the robot moved meanwhile
  ASSERT_EQ(c.result.faults.size(), 1u);
  EXPECT_EQ(c.result.faults[0].affected, 10);
  EXPECT_NEAR(c.result.faults[0].largest_jump.translation,
              before.pose.distanceTo(c.odometry[61].pose), 1e-12);
  OdometryOfLog log;
  SlamInputLog::load((dir / "slam_inputs.bin").string()).replay(log);
  ASSERT_EQ(log.readings.size(), c.odometry.size());
  for (size_t i = 0; i < c.odometry.size(); ++i) {
    EXPECT_TRUE(samePose(log.readings[i].pose, c.odometry[i].pose)) << i;
  }
  std::filesystem::remove_all(dir);
}

// A recording holds what the enabled sensors' entries say it holds, and nothing else but the
// SLAM input log.
TEST(MessagePathTest, ARecordingHoldsWhatEachSensorDeclares) {
  const ScenarioConfig config = loadScenario(test::sourceDir() + "/scenarios/all_sensors.yaml",
                                             {"duration=0.5", "expect={}"}, kResources);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "slamsim_message_path_recording";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  RunOptions options;
  options.record_dir = dir.string();
  runScenario(config, options);
  std::set<std::string> declared = {"slam_inputs.bin"};
  for (const SensorEntry& e : SensorRegistry::instance().entries()) {
    if (!e.enabled(config.sensors)) continue;
    ASSERT_FALSE(e.recorded.empty()) << e.name;
    bool any = false;
    for (const std::string& f : e.recorded) {
      declared.insert(f);
      any |= std::filesystem::exists(dir / f);
    }
    EXPECT_TRUE(any) << e.name << " recorded none of its streams";
  }
  for (const auto& f : std::filesystem::directory_iterator(dir)) {
    const std::string name = f.path().filename().string() + (f.is_directory() ? "/" : "");
    EXPECT_TRUE(declared.count(name)) << name << " is no enabled sensor's";
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace slamsim::harness
