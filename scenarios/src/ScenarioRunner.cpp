#include "scenario/ScenarioRunner.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "sim/LockstepScheduler.h"
#include "sim/MecanumDrive.h"
#include "sim/Scene.h"
#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/TumTrajectory.h"

#ifndef SLAMSIM_VERSION
#define SLAMSIM_VERSION "unknown"
#endif
#ifndef SLAMSIM_GIT_REVISION
#define SLAMSIM_GIT_REVISION "unknown"
#endif

namespace slamsim::scenario {
namespace fs = std::filesystem;

namespace {

void evaluateExpectations(const ScenarioConfig& config, RunResult& result) {
  if (config.expect.route_end_error_max) {
    const double limit = *config.expect.route_end_error_max;
    result.expectations.push_back(
        {"route_end_error_max", result.route_end_error, limit, result.route_end_error <= limit});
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
  j["expectations"] = list;
  j["passed"] = allExpectationsPassed();
  j["timing"] = {{"wall_time_s", wall_time},
                 {"real_time_factor", wall_time > 0.0 ? sim_duration / wall_time : 0.0}};
  return j;
}

RunResult runScenario(const ScenarioConfig& config, const ProgressCallback& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  const sim::RobotDescription robot = sim::RobotDescription::load(config.robot_yaml);
  sim::Scene scene = sim::Scene::create(config.world_xml, robot, config.start, config.physics);
  sim::MecanumDrive drive(scene);
  sim::RouteFollower follower(config.route, config.start);
  sim::LockstepScheduler clock(config.physics.dt);

  RunResult result;
  result.route_length = follower.length();
  const double control_period = 1.0 / config.control_rate;
  clock.addController("route_follower", config.control_rate, [&](double t) {
    const core::Twist2 twist = follower.update(scene.basePose2(), control_period);
    drive.command(twist);
    if (follower.finished() && result.route_completion_time < 0.0) {
      result.route_completion_time = t;
    }
  });
  clock.addObserver("ground_truth", config.ground_truth_rate,
                    [&](double t) { result.ground_truth.push_back(scene.basePose(t)); });

  const std::int64_t total_steps = clock.stepsFor(config.duration);
  const std::int64_t steps_per_report = std::max<std::int64_t>(1, clock.stepsFor(1.0));
  for (std::int64_t done = 0; done < total_steps; done += steps_per_report) {
    clock.run(std::min(steps_per_report, total_steps - done), [&] { scene.step(); });
    if (progress) {
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      progress(clock.time(), config.duration, wall);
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

void writeRunOutputs(const std::string& out_dir, const ScenarioConfig& config,
                     const RunResult& result) {
  const fs::path target(out_dir);
  const fs::path staging = target.string() + ".partial-" + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(staging, ec);
  if (!fs::create_directories(staging, ec) && ec) {
    throw core::IoError("cannot create " + staging.string() + ": " + ec.message());
  }
  try {
    core::writeTum((staging / "gt.tum").string(), result.ground_truth);
    core::writeFileAtomically((staging / "run.json").string(), runJson(config).dump(2) + "\n");
    core::writeFileAtomically((staging / "metrics.json").string(),
                              result.metricsJson().dump(2) + "\n");
    if (!fs::exists(target)) {
      fs::rename(staging, target);
      return;
    }
    // An existing folder keeps whatever else it holds; each output replaces its old file.
    for (const auto& entry : fs::directory_iterator(staging)) {
      fs::rename(entry.path(), target / entry.path().filename());
    }
    fs::remove_all(staging);
  } catch (const fs::filesystem_error& e) {
    fs::remove_all(staging, ec);
    throw core::IoError(std::string("cannot write outputs to ") + out_dir + ": " + e.what());
  } catch (...) {
    fs::remove_all(staging, ec);
    throw;
  }
}

}  // namespace slamsim::scenario
