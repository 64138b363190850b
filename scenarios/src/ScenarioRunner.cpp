#include "scenario/ScenarioRunner.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "scenario/SensorRecorder.h"
#include "sensors_sim/ImuSensor.h"
#include "sensors_sim/Lidar2dSensor.h"
#include "sensors_sim/Lidar3dSensor.h"
#include "sensors_sim/RgbdCamera.h"
#include "sensors_sim/TotalStationSensor.h"
#include "sensors_sim/WheelEncoderSensor.h"
#include "sim/LockstepScheduler.h"
#include "sim/MecanumDrive.h"
#include "sim/Scene.h"
#include "slam_core/geometry/TrajectoryInterpolation.h"
#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/MapImage.h"
#include "slam_core/io/MapServerFormat.h"
#include "slam_core/io/TumTrajectory.h"
#include "slam_core/mapping/OccupancyGrid.h"
#include "slam_core/odometry/WheelOdometry.h"
#include "slam_core/pipelines/EkfOdometry.h"
#include "slam_core/pipelines/LidarOdometry.h"

#ifndef SLAMSIM_VERSION
#define SLAMSIM_VERSION "unknown"
#endif
#ifndef SLAMSIM_GIT_REVISION
#define SLAMSIM_GIT_REVISION "unknown"
#endif

namespace slamsim::scenario {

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
  if (config.expect.route_complete) {
    const bool wanted = *config.expect.route_complete;
    result.expectations.push_back({"route_complete", result.route_completed ? 1.0 : 0.0,
                                   wanted ? 1.0 : 0.0, result.route_completed == wanted});
  }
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
    const core::TrajectoryErrors& t = *trajectory_errors;
    j["slam"] = {{"poses", t.poses},
                 {"ate_rmse_m", t.ate_rmse},
                 {"ate_rmse_aligned_m", t.ate_rmse_aligned},
                 {"ate_max_m", t.ate_max},
                 {"rpe_per_m", t.rpe_per_m},
                 {"rpe_per_s_m", t.rpe_per_s},
                 {"rpe_rot_per_s_rad", t.rpe_rot_per_s}};
    if (map_agreement) {
      j["slam"]["map"] = {{"precision", map_agreement->precision},
                          {"recall", map_agreement->recall},
                          {"iou", map_agreement->iou},
                          {"estimated_occupied_cells", map_agreement->estimated_occupied},
                          {"true_occupied_cells", map_agreement->true_occupied}};
    }
  }
  j["expectations"] = list;
  j["passed"] = allExpectationsPassed();
  j["timing"] = {{"wall_time_s", wall_time},
                 {"real_time_factor", wall_time > 0.0 ? sim_duration / wall_time : 0.0}};
  return j;
}

namespace {

// The lidar site's pose in the base frame (planar part), for the laser pose of ROBOTLASER1.
core::Pose2 lidarOffset(const sim::Scene& scene, const std::string& mount) {
  const core::Pose2 base = scene.basePose2();
  const int site = scene.mountSite(mount);
  const mjtNum* p = scene.data()->site_xpos + 3 * site;
  const mjtNum* R = scene.data()->site_xmat + 9 * site;
  return base.between({p[0], p[1], std::atan2(R[3], R[0])});
}

}  // namespace

RunResult runScenario(const ScenarioConfig& config, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const sim::RobotDescription robot = sim::RobotDescription::load(config.robot_yaml);
  sim::Scene scene = sim::Scene::create(config.world_xml, robot, config.start, config.physics);
  sim::MecanumDrive drive(scene);
  sim::RouteFollower follower(config.route, config.start);
  sim::LockstepScheduler clock(config.physics.dt);
  const double physics_rate = 1.0 / config.physics.dt;

  RunResult result;
  result.route_length = follower.length();
  std::unique_ptr<SensorRecorder> recorder;
  if (!options.record_dir.empty()) recorder = std::make_unique<SensorRecorder>(options.record_dir);

  const double control_period = 1.0 / config.control_rate;
  clock.addController("route_follower", config.control_rate, [&](double t) {
    const core::Twist2 twist = follower.update(scene.basePose2(), control_period);
    drive.command(twist);
    if (follower.finished() && result.route_completion_time < 0.0) {
      result.route_completion_time = t;
    }
  });

  // Observers, in this registration order (it decides the order within one step):
  // ground truth, encoders (and wheel odometry), IMU, 2D lidar, 3D lidar, RGB-D, total station.
  clock.addObserver("ground_truth", config.ground_truth_rate,
                    [&](double t) { result.ground_truth.push_back(scene.basePose(t)); });

  const SensorsConfig& sc = config.sensors;
  // The SLAM pipeline: lidar_odom runs in the 2D lidar's observer after each completed scan;
  // the EKF pipelines also predict from the encoder (and IMU) observers.
  std::unique_ptr<core::LidarOdometry> slam;
  std::unique_ptr<core::EkfOdometry> ekf;
  if (config.slam_pipeline == "lidar_odom") {
    slam = std::make_unique<core::LidarOdometry>();
    slam->setInitialPose(config.start);  // the harness shares the start frame
  } else if (config.slam_pipeline == "ekf_le" || config.slam_pipeline == "ekf_lei") {
    core::EkfOdometrySettings settings;
    settings.use_imu = config.slam_pipeline == "ekf_lei";
    settings.imu = config.slam_imu_noise;
    ekf = std::make_unique<core::EkfOdometry>(config.start, settings);
  }
  std::vector<core::PosePair> pairs;
  core::OccupancyGrid grid;

  std::unique_ptr<sensors::WheelEncoderSensor> encoders;
  core::WheelOdometry odometry(robot.kinematics(), config.start);
  if (sc.encoders) {
    encoders = std::make_unique<sensors::WheelEncoderSensor>(*sc.encoders, scene, config.seed);
    clock.addObserver("encoders", sc.encoders->rate, [&](double t) {
      const core::WheelEncoderSample sample = encoders->sample(t);
      const core::Pose2 before = odometry.pose();
      odometry.update(sample);
      if (ekf) ekf->addOdometry(before.between(odometry.pose()), sample.time);
      ++result.sensor_counts["encoder_samples"];
      if (recorder) {
        recorder->encoders(sample);
        recorder->odometry(t, odometry.pose(), odometry.velocity());
      }
    });
  }
  std::unique_ptr<sensors::ImuSensor> imu;
  if (sc.imu) {
    imu = std::make_unique<sensors::ImuSensor>(*sc.imu, scene, config.seed);
    clock.addObserver("imu", sc.imu->rate, [&](double t) {
      const core::ImuSample sample = imu->sample(t);
      if (ekf) ekf->addImu(sample);
      ++result.sensor_counts["imu_samples"];
      if (recorder) recorder->imu(sample);
    });
  }
  std::unique_ptr<sensors::Lidar2dSensor> lidar;
  struct ScanStart {
    core::Pose2 odom, truth;
    core::Twist2 velocity;
  } scan_start;
  core::Pose2 lidar_mount;
  if (sc.lidar2d) {
    lidar = std::make_unique<sensors::Lidar2dSensor>(*sc.lidar2d, scene, config.seed);
    lidar_mount = lidarOffset(scene, sc.lidar2d->mount);
    clock.addObserver("lidar2d", lidar->updateRate(physics_rate), [&](double t) {
      // Poses for the CARMEN line are those of the step that measured the scan's first beam.
      if (lidar->scanStartsBy(t)) {
        scan_start = {odometry.pose(), scene.basePose2(), odometry.velocity()};
      }
      const std::optional<core::LidarScan> scan = lidar->update(t);
      if (!scan) return;
      ++result.sensor_counts["lidar2d_scans"];
      if (slam) {
        const core::Pose2 pose = slam->process(
            *scan, sc.encoders ? std::optional<core::Pose2>(scan_start.odom) : std::nullopt,
            lidar_mount,
            sc.encoders ? std::optional<core::Twist2>(scan_start.velocity) : std::nullopt);
        result.estimate.push_back(core::toPose3(pose, scan->time));
        pairs.push_back({scan->time, pose, scan_start.truth});
        grid.insert(*scan, pose.compose(lidar_mount));
      }
      if (ekf) {
        // The filter's time is the scan's last beam, this step: the scan is de-skewed to it.
        const core::Pose2 pose = ekf->correct(*scan, lidar_mount, odometry.velocity());
        result.estimate.push_back(core::toPose3(pose, t));
        pairs.push_back({t, pose, scene.basePose2()});
        grid.insert(*scan, pose.compose(lidar_mount));  // map points are de-skewed to the end
      }
      if (recorder) {
        recorder->laser(*scan, scan_start.odom.compose(lidar_mount), scan_start.odom,
                        scan_start.velocity, scan_start.truth);
      }
    });
  }
  std::unique_ptr<sensors::Lidar3dSensor> lidar3d;
  if (sc.lidar3d) {
    lidar3d = std::make_unique<sensors::Lidar3dSensor>(*sc.lidar3d, scene, config.seed);
    clock.addObserver("lidar3d", physics_rate, [&](double t) {
      const std::optional<core::PointCloud> cloud = lidar3d->update(t);
      if (!cloud) return;
      ++result.sensor_counts["lidar3d_scans"];
      if (recorder) recorder->lidar3d(*cloud);
    });
  }
  std::unique_ptr<sensors::RgbdCamera> rgbd;
  if (sc.rgbd) {
    rgbd = std::make_unique<sensors::RgbdCamera>(*sc.rgbd, scene, config.seed);
    clock.addObserver("rgbd", sc.rgbd->rate, [&](double t) {
      const core::RgbdFrame frame = rgbd->capture(t);
      ++result.sensor_counts["rgbd_frames"];
      if (recorder) recorder->rgbd(frame);
    });
  }
  std::unique_ptr<sensors::TotalStationSensor> total_station;
  if (sc.total_station) {
    total_station = std::make_unique<sensors::TotalStationSensor>(
        *sc.total_station, sensors::Survey::load(sc.survey_yaml), scene, config.seed);
    clock.addObserver("total_station", physics_rate, [&](double t) {
      for (const core::TotalStationObservation& o : total_station->update(t)) {
        ++result.sensor_counts[o.target == "prism" ? "total_station_prism"
                                                   : "total_station_control_points"];
        if (recorder) recorder->totalStation(o);
      }
    });
  }

  const std::int64_t total_steps = clock.stepsFor(config.duration);
  const std::int64_t steps_per_report = std::max<std::int64_t>(1, clock.stepsFor(1.0));
  for (std::int64_t done = 0; done < total_steps; done += steps_per_report) {
    clock.run(std::min(steps_per_report, total_steps - done), [&] { scene.step(); });
    if (options.progress) {
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      options.progress(clock.time(), config.duration, wall);
    }
  }
  if (total_station) {
    result.sensor_counts["total_station_prism_lost"] = total_station->lost();
  }
  if (recorder) recorder->close();
  if (slam || ekf) {
    result.trajectory_errors = core::evaluateTrajectory(pairs);
    result.map = grid.toRaster();
    if (sim::fileExists(config.floorplan_yaml)) {
      result.floor_plan = core::readMapServer(config.floorplan_yaml);
      result.map_agreement = core::compareMaps(*result.map, *result.floor_plan);
    }
  }

  result.physics_steps = clock.stepCount();
  result.sim_duration = clock.time();
  result.route_completed = follower.finished();
  const core::Pose2 end = scene.basePose2();
  result.route_end_error = std::hypot(end.x - follower.goal().x(), end.y - follower.goal().y());
  evaluateExpectations(config, result);
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

nlohmann::ordered_json runJson(const ScenarioConfig& config) {
  nlohmann::ordered_json j;
  j["scenario"] = config.source;
  j["seed"] = config.seed;
  j["config"] = config.toJson();
  j["versions"] = {{"slamsim", SLAMSIM_VERSION},
                   {"git", SLAMSIM_GIT_REVISION},
                   {"mujoco", mj_version()},
                   {"compiler", __VERSION__}};
  return j;
}

void writeRunOutputs(const std::string& dir, const ScenarioConfig& config,
                     const RunResult& result) {
  core::writeTum(dir + "/gt.tum", result.ground_truth);
  core::writeFileAtomically(dir + "/run.json", runJson(config).dump(2) + "\n");
  core::writeFileAtomically(dir + "/metrics.json", result.metricsJson().dump(2) + "\n");
  if (!result.estimate.empty()) core::writeTum(dir + "/estimate.tum", result.estimate);
  if (result.map) {
    core::writeMapServer(dir + "/map", *result.map);
    core::writeFileAtomically(dir + "/map.png", core::encodeMapPng(*result.map));
    if (result.floor_plan) {
      core::writeFileAtomically(dir + "/overlay.png",
                                core::encodeOverlayPng(*result.map, *result.floor_plan));
    }
  }
}

}  // namespace slamsim::scenario
