#include "harness/run/ReplayRun.h"

#include <chrono>
#include <fstream>
#include <sstream>

#include "config/ConfigNode.h"
#include "harness/outputs/SlamOutputs.h"
#include "harness/run/SlamFeed.h"
#include "sim/MujocoModel.h"
#include "sim/RobotDescription.h"
#include "slam_core/io/AtomicFile.h"
#include "slam_core/pipelines/PipelineRegistry.h"

namespace slamsim::harness {

namespace {

// What a replay needs of the recorded run's run.json.
struct RecordedRun {
  std::string world;
  std::string robot;
  core::Pose2 start;
  std::uint64_t seed = 0;
  nlohmann::ordered_json slam;          // the slam: section as it ran
  std::optional<std::string> pipeline;  // the pipeline that ran, none when none did
};

std::string inputsPath(const std::string& dir) { return dir + "/sensors/slam_inputs.bin"; }

RecordedRun readRecordedRun(const std::string& dir) {
  const std::string path = dir + "/run.json";
  std::ifstream in(path);
  if (!in) {
    throw config::ConfigError("replay: " + dir + " is not a run directory (no run.json)");
  }
  if (!sim::fileExists(inputsPath(dir))) {
    throw config::ConfigError("replay: " + dir +
                              " has no sensors/slam_inputs.bin (run the scenario with "
                              "--record-sensors)");
  }
  RecordedRun run;
  try {
    const nlohmann::ordered_json j = nlohmann::ordered_json::parse(in);
    const nlohmann::ordered_json& c = j.at("config");
    run.world = c.at("world").get<std::string>();
    run.robot = c.value("robot", "mecanum");
    run.start = {c.at("start").at("x").get<double>(), c.at("start").at("y").get<double>(),
                 c.at("start").at("yaw").get<double>()};
    run.seed = j.at("seed").get<std::uint64_t>();
    run.slam = c.at("slam");
    const std::string name = run.slam.value("pipeline", "none");  // run.json's word for none
    if (name != "none") run.pipeline = name;
  } catch (const nlohmann::json::exception& e) {
    throw config::ConfigError(path + ": not a slamsim run.json (" + e.what() + ")");
  }
  return run;
}

// The pipeline's settings: the recorded ones for the recorded pipeline, else its defaults;
// then the overrides.
std::shared_ptr<const core::PipelineSettings> readSettings(const core::PipelineEntry& entry,
                                                           const RecordedRun& run,
                                                           const ReplayOptions& options) {
  const bool same = run.pipeline == entry.name;
  nlohmann::ordered_json slam = same ? run.slam : nlohmann::ordered_json::object();
  slam["pipeline"] = entry.name;
  // JSON is YAML: the echo reads back through the same validated reader as a scenario's.
  const config::ConfigNode node = config::ConfigNode::loadString(
      slam.dump(), options.run_dir + "/run.json (slam)", options.overrides);
  node.getString("pipeline", entry.name);
  std::shared_ptr<const core::PipelineSettings> settings = entry.read(node);
  node.done();
  return settings;
}

void checkInputs(const core::PipelineEntry& entry, const SlamInputCounts& have,
                 const std::string& dir) {
  for (core::MessageKind kind : entry.inputs.required.list()) {
    if (have.of(kind) > 0) continue;
    throw config::ConfigError("replay: pipeline " + entry.name + " needs " +
                              core::messageKindDescription(kind) + "; the recording in " + dir +
                              " has none");
  }
}

// metrics.json's `inputs`: the recording's messages of each kind. Odometry, IMU samples, scans
// and clouds are always listed (a recording has held them since its first format), later
// kinds when the recording has them.
nlohmann::ordered_json inputsJson(const SlamInputCounts& counts) {
  using core::MessageKind;
  const std::pair<MessageKind, const char*> always[] = {{MessageKind::kOdometry, "odometry"},
                                                        {MessageKind::kImu, "imu"},
                                                        {MessageKind::kLidar2d, "scans"},
                                                        {MessageKind::kLidar3d, "clouds"}};
  nlohmann::ordered_json j;
  for (const auto& [kind, key] : always) j[key] = counts.of(kind);
  for (MessageKind kind : {MessageKind::kTotalStation, MessageKind::kRgbd}) {
    if (counts.of(kind) > 0) j[core::messageKindName(kind)] = counts.of(kind);
  }
  return j;
}

}  // namespace

ReplayResult runReplay(const ReplayOptions& options, const sim::ResourceLocator& resources) {
  const auto wall_start = std::chrono::steady_clock::now();
  const RecordedRun run = readRecordedRun(options.run_dir);
  ReplayResult replay;
  replay.pipeline = options.pipeline.empty() ? run.pipeline.value_or("") : options.pipeline;
  if (replay.pipeline.empty()) {
    throw config::ConfigError("replay: the run in " + options.run_dir +
                              " had no pipeline; name one with --pipeline");
  }
  const core::PipelineEntry& entry = core::PipelineRegistry::instance().find(replay.pipeline);
  const std::shared_ptr<const core::PipelineSettings> settings = readSettings(entry, run, options);
  replay.settings = settings->echo();
  replay.seed = options.seed.value_or(run.seed);
  const std::string inputs = inputsPath(options.run_dir);
  const SlamInputLog log = SlamInputLog::load(inputs);
  checkInputs(entry, log.counts(), options.run_dir);

  std::unique_ptr<core::SlamPipeline> pipeline = entry.create(*settings, run.start, replay.seed);
  // The recording is of a simulated robot, whose drive its description gives.
  pipeline->setDrive(sim::RobotDescription::load(resources.robotYaml(run.robot)).drive());
  SlamFeed feed(std::move(pipeline), entry.inputs, nullptr);
  log.replay(feed);
  replay.inputs = log.counts();
  // The world without the robot: the same static surfaces the live run's map was scored on.
  const std::string world_xml = resources.worldXml(run.world);
  feed.finish(replay.result, resources.worldDir(run.world) + "/floorplan.yaml",
              [&world_xml](const Eigen::AlignedBox3d& region) {
                const sim::MujocoModel world = sim::MujocoModel::fromFile(world_xml);
                return referenceSurfaces(world.model(), world.data(), region);
              });
  replay.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return replay;
}

void writeReplayOutputs(const std::string& dir, const ReplayOptions& options,
                        const ReplayResult& replay) {
  const RunResult& r = replay.result;
  const std::string gt = options.run_dir + "/gt.tum";
  if (sim::fileExists(gt)) {
    std::ifstream in(gt, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    core::writeFileAtomically(dir + "/gt.tum", bytes.str());
  }
  writeSlamOutputs(dir, {r.estimate, r.estimate_online, r.map ? &*r.map : nullptr,
                         r.floor_plan ? &*r.floor_plan : nullptr, r.map_cloud, r.slam_files});
  nlohmann::ordered_json metrics;
  metrics["replay_of"] = options.run_dir;
  metrics["inputs"] = inputsJson(replay.inputs);
  // The same slam object as the live run's metrics.json, and its timing apart.
  const nlohmann::ordered_json full = r.metricsJson();
  if (full.contains("slam")) metrics["slam"] = full["slam"];
  metrics["timing"] = timingJson(replay.wall_time, std::nullopt, r.slam_counters, "slam_");
  core::writeFileAtomically(dir + "/metrics.json", metrics.dump(2) + "\n");
  nlohmann::ordered_json run;
  run["replay_of"] = options.run_dir;
  run["seed"] = replay.seed;
  run["slam"] = {{"pipeline", replay.pipeline}};
  run["slam"].update(replay.settings);
  run["versions"] = versionsJson();
  core::writeFileAtomically(dir + "/run.json", run.dump(2) + "\n");
}

}  // namespace slamsim::harness
