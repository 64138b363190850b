#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "harness/faults/DeliveryQueue.h"
#include "harness/faults/FaultInjector.h"
#include "harness/recording/SensorRecorder.h"
#include "harness/recording/SlamInputLog.h"
#include "harness/results/RunResult.h"
#include "harness/run/SlamFeed.h"
#include "harness/scenario/ScenarioConfig.h"
#include "harness/scenario/SensorWiring.h"
#include "sensors_sim/RayCaster.h"
#include "sim/LockstepScheduler.h"
#include "sim/MecanumDrive.h"
#include "sim/RouteFollower.h"
#include "sim/Scene.h"
#include "sim/TwistSchedule.h"
#include "slam_core/messages/TotalStationObservation.h"
#include "slam_core/pipelines/SlamPipeline.h"

namespace slamsim::harness {

// The latest measurements of a run in progress, for a window that shows them (kept only when
// RunOptions::live_view asks for them, so a headless run copies nothing).
struct LiveMeasurements {
  std::optional<core::LidarScan> scan;                               // the last 2D scan
  Eigen::Isometry3d laser_in_world = Eigen::Isometry3d::Identity();  // at its last beam
  std::optional<core::PointCloud> cloud;  // the last 3D scan, in its lidar's frame
  Eigen::Isometry3d lidar3d_in_world = Eigen::Isometry3d::Identity();
  std::optional<core::TotalStationObservation> prism;          // the last sighting of the prism
  Eigen::Vector3d station_position = Eigen::Vector3d::Zero();  // of the station that sighted it
};

// One scenario run in progress: the simulation, its sensors and the SLAM pipeline wired to one
// lockstep clock, advanced a number of steps at a time. runScenario() advances it to the end;
// a viewer advances it frame by frame, looks at it in between, and may take over the drive.
//
// The drive, at every control tick: the route follower until the scenario's drive commands
// start, then those commands; a take-over replaces both from the next tick for good. Every
// twist that is not the follower's is logged at the tick it took effect, so a run driven by
// hand is replayed exactly by a scenario with those commands (driveLog()).
class LiveRun : public SensorWiring {
 public:
  LiveRun(const ScenarioConfig& config, const RunOptions& options);
  ~LiveRun() override;
  LiveRun(const LiveRun&) = delete;
  LiveRun& operator=(const LiveRun&) = delete;

  // Advances up to `steps` physics steps, never past the scenario's duration.
  void advance(std::int64_t steps);
  bool reachedEnd() const { return clock_.stepCount() >= total_steps_; }
  double time() const { return clock_.time(); }
  std::int64_t stepCount() const { return clock_.stepCount(); }
  std::int64_t stepsFor(double seconds) const { return clock_.stepsFor(seconds); }
  double wallTime() const;  // s since the run was built

  // Drives with `twist` from the next control tick on, instead of the route or the commands.
  void takeOver(const core::Twist2& twist) { manual_twist_ = twist; }
  bool takenOver() const { return manual_twist_.has_value(); }
  // The drive commands a replay needs, each at the tick it took effect: the scenario's own as
  // far as they were reached, then the take-over's.
  const std::vector<sim::TimedTwist>& driveLog() const { return drive_log_; }

  // The run as it stands, for a view.
  const sim::Scene& liveScene() const { return scene_; }
  const core::SlamPipeline* pipeline() const { return feed_->pipeline(); }
  const std::vector<core::StampedPose3>& groundTruth() const { return result_.ground_truth; }
  // Each pose as the pipeline gave it so far (2D, also for 3D pipelines).
  const std::vector<core::PoseEstimate>& onlineEstimates() const { return feed_->online(); }
  const LiveMeasurements& measurements() const { return live_; }
  const sim::RouteFollower* routeFollower() const { return follower_.get(); }

  // Ends the run where it stands: the pipeline's final answers, scored; expectations checked.
  RunResult finish();

  // SensorWiring: what the sensors' registry entries see of this run.
  sim::Scene& scene() override { return scene_; }
  const sensors::RayCaster& rays() override;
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
  const sim::RobotDescription& robot() const override { return robot_; }
  core::Pose2 start() const override { return config_.start; }
  void startMessage(core::SlamMessage message) override;
  void publish(core::SlamMessage message, const MessageTruth& truth, double sent) override;
  void scanStarts() override { truth_at_scan_start_ = scene_.basePose2(); }
  MessageTruth scanCompleted(double start, double end) override;
  MessageTruth truthNow() const override;

 private:
  void createPipeline();
  void addDrive();
  core::Twist2 driveTwist(double time, double control_period);
  void addObservers();
  void assessFaults();
  void scoreRoute();
  // Keeps what a window shows of a message.
  void show(const core::SlamMessage& message);

  const ScenarioConfig& config_;
  RunOptions options_;
  std::chrono::steady_clock::time_point wall_start_;
  sim::RobotDescription robot_;
  sim::Scene scene_;
  sim::MecanumDrive drive_;
  std::unique_ptr<sim::RouteFollower> follower_;  // null for a scenario without a route
  sim::TwistSchedule commands_;
  std::optional<core::Twist2> manual_twist_;
  std::vector<sim::TimedTwist> drive_log_;
  sim::LockstepScheduler clock_;
  std::int64_t total_steps_ = 0;
  std::unique_ptr<SensorRecorder> recorder_;
  std::unique_ptr<sensors::RayCaster> rays_;
  std::unique_ptr<SlamInputLogWriter> input_log_;  // sensors/slam_inputs.bin when recording
  std::unique_ptr<SlamFeed> feed_;
  core::MessageKinds passed_on_;  // the kinds the SLAM side is handed
  FaultInjector faults_;
  DeliveryQueue delivery_;
  RunResult result_;
  core::Pose2 truth_at_scan_start_;
  std::vector<std::function<void()>> at_end_;
  LiveMeasurements live_;
  bool finished_ = false;
};

}  // namespace slamsim::harness
