// The slamsim command line: run scenarios, list resources, generate floor plans.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "config/ConfigNode.h"
#include "harness/dataset/DatasetRun.h"
#include "harness/outputs/OutputStaging.h"
#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/MapServerFormat.h"
#include "slam_core/io/PcdFile.h"
#include "slam_core/pipelines/PipelineRegistry.h"
#ifdef SLAMSIM_WITH_SIM
#include "RunSummary.h"
#include "SweepCommand.h"
#include "ViewCommand.h"
#include "harness/report/ProgressMeter.h"
#include "harness/run/ReplayRun.h"
#include "harness/run/ScenarioRunner.h"
#include "harness/scenario/ScenarioConfig.h"
#include "sensors_sim/WorldSurfaceSampler.h"
#include "sim/FloorPlanRasterizer.h"
#include "sim/MujocoModel.h"
#include "sim/ResourceLocator.h"
#endif

namespace {

using namespace slamsim;

constexpr int kExitOk = 0;
constexpr int kExitExpectationFailed = 1;
constexpr int kExitBadInput = 2;

#ifdef SLAMSIM_WITH_SIM
struct RunArgs {
  std::string scenario;
  std::string out;
  long long seed = -1;
  std::vector<std::string> overrides;
  bool record_sensors = false;
  bool force = false;
};

int runCommand(const RunArgs& args) {
  const sim::ResourceLocator resources;
  std::vector<std::string> overrides = args.overrides;
  if (args.seed >= 0) overrides.push_back("seed=" + std::to_string(args.seed));
  const harness::ScenarioConfig config =
      harness::loadScenario(resources.scenarioPath(args.scenario), overrides, resources);

  // A bar on a terminal; on CI logs and in sweep workers one plain line per tenth of the run.
  harness::ProgressMeter meter(stderr, ::isatty(STDERR_FILENO) != 0, 0.1);
  const harness::ProgressCallback progress = [&meter](double t, double total, double wall) {
    char detail[64];
    std::snprintf(detail, sizeof detail, "s simulated, %.1fx real time",
                  wall > 0.0 ? t / wall : 0.0);
    meter.update(t, total, detail);
  };
  harness::OutputStaging staging(args.out, args.force);
  harness::RunOptions options;
  options.progress = progress;
  if (args.record_sensors) options.record_dir = staging.path() + "/sensors";
  const harness::RunResult result = harness::runScenario(config, options);
  meter.finish();
  harness::writeRunOutputs(staging.path(), config, result);
  staging.commit();

  slamsim::app::printRunSummary(config, result, args.out, args.record_sensors);
  return result.allExpectationsPassed() ? kExitOk : kExitExpectationFailed;
}

// A recorded run's SLAM inputs through a pipeline again, without physics.
int replayCommand(const harness::ReplayOptions& options, const std::string& out, bool force) {
  const sim::ResourceLocator resources;
  harness::OutputStaging staging(out, force);
  const harness::ReplayResult replay = harness::runReplay(options, resources);
  harness::writeReplayOutputs(staging.path(), options, replay);
  staging.commit();
  std::string held;
  for (core::MessageKind kind : core::allMessageKinds()) {
    const long long n = static_cast<long long>(replay.inputs.of(kind));
    if (n > 0)
      held += (held.empty() ? "" : ", ") + std::to_string(n) + " " + core::messageKindName(kind);
  }
  std::printf("%s: %s messages through %s in %.2f s wall, seed %llu\n", options.run_dir.c_str(),
              held.empty() ? "no" : held.c_str(), replay.pipeline.c_str(), replay.wall_time,
              static_cast<unsigned long long>(replay.seed));
  const harness::RunResult& r = replay.result;
  if (r.trajectory_errors) {
    std::printf("slam %s: ATE RMSE %.4f m (aligned %.4f), online %.4f m\n", replay.pipeline.c_str(),
                r.trajectory_errors->ate_rmse, r.trajectory_errors->ate_rmse_aligned,
                r.online_errors ? r.online_errors->ate_rmse : 0.0);
  }
  std::printf("outputs: %s/{estimate.tum,estimate_online.tum,metrics.json,run.json,...}\n",
              out.c_str());
  return kExitOk;
}

int listCommand() {
  const sim::ResourceLocator resources;
  std::printf("resources: %s\n", resources.root().c_str());
  std::printf("scenarios:\n");
  // Names `run` accepts from any directory, and where the files are.
  for (const std::string& s : resources.scenarios()) {
    const std::string name = std::filesystem::path(s).stem().string();
    std::printf("  %-24s %s/%s\n", name.c_str(), resources.root().c_str(), s.c_str());
  }
  std::printf("worlds:\n");
  for (const std::string& w : resources.worlds()) std::printf("  %s\n", w.c_str());
  std::printf("robots:\n");
  for (const std::string& r : resources.robots()) std::printf("  %s\n", r.c_str());
  return kExitOk;
}

int floorplanCommand(const std::string& world, std::string out_stem,
                     const sim::FloorPlanSettings& settings) {
  const sim::ResourceLocator resources;
  const std::string xml = resources.worldXml(world);
  if (!sim::fileExists(xml)) {
    throw config::ConfigError("floorplan: unknown world '" + world + "' (no " + xml + ")");
  }
  if (out_stem.empty()) out_stem = resources.worldDir(world) + "/floorplan";
  const sim::MujocoModel model = sim::MujocoModel::fromFile(xml);
  core::OccupancyRaster raster;
  try {
    raster = sim::FloorPlanRasterizer(settings).rasterize(model);
  } catch (const sim::SimError& e) {
    throw sim::SimError(xml + ": " + e.what());  // the rasteriser knows geoms, not files
  }
  core::writeMapServer(out_stem, raster);
  std::printf("%s: %dx%d cells of %.3f m at z = %.2f m -> %s.pgm, %s.yaml\n", world.c_str(),
              raster.width(), raster.height(), raster.resolution(), settings.height,
              out_stem.c_str(), out_stem.c_str());
  return kExitOk;
}
// The world's surfaces as a point cloud (the reference 3D maps are scored against), for a
// viewer such as CloudCompare: every face the lidars can see, on a grid of `spacing` cells.
int truthCloudCommand(const std::string& world, const std::string& out, double spacing) {
  const sim::ResourceLocator resources;
  const std::string xml = resources.worldXml(world);
  if (!sim::fileExists(xml)) {
    throw config::ConfigError("truthcloud: unknown world '" + world + "' (no " + xml + ")");
  }
  const sim::MujocoModel model = sim::MujocoModel::fromFile(xml);
  sensors::SurfaceSampling sampling;
  sampling.spacing = spacing;
  sampling.region = sensors::worldSurfaceBounds(model.model(), model.data());
  std::vector<Eigen::Vector3f> cloud;
  try {
    cloud = sensors::sampleWorldSurfaces(model.model(), model.data(), sampling);
  } catch (const std::invalid_argument& e) {
    throw sim::SimError(xml + ": " + e.what());
  }
  core::writeFileAtomically(out, core::encodePcdPoints(cloud));
  std::printf(
      "%s: %zu points, %.3f m apart, in [%.1f, %.1f] x [%.1f, %.1f] x [%.1f, %.1f] m -> %s\n",
      world.c_str(), cloud.size(), spacing, sampling.region.min().x(), sampling.region.max().x(),
      sampling.region.min().y(), sampling.region.max().y(), sampling.region.min().z(),
      sampling.region.max().z(), out.c_str());
  return kExitOk;
}
#endif  // SLAMSIM_WITH_SIM

void printRelations(const char* label, const core::RelationsResult& r) {
  std::printf("%s (%zu used, %zu missing): translation %.4f +- %.4f m, rotation %.3f +- %.3f deg\n",
              label, r.used, r.missing, r.trans_mean, r.trans_std, r.rot_mean * 180 / M_PI,
              r.rot_std * 180 / M_PI);
}

int datasetCommand(const harness::DatasetOptions& options, const std::string& out, bool force) {
  harness::OutputStaging staging(out, force);
  const harness::DatasetResult result = harness::runDataset(options);
  harness::writeDatasetOutputs(staging.path(), options, result);
  staging.commit();
  std::printf("%s: %d scans, %.0f s of data in %.2f s wall (%.0fx real time), pipeline %s\n",
              options.log_path.c_str(), result.scans, result.data_duration, result.wall_time,
              result.wall_time > 0 ? result.data_duration / result.wall_time : 0.0,
              options.pipeline.c_str());
  if (result.relations) {
    std::printf("relations: %s\n", result.relations_path.c_str());
    printRelations("  final trajectory", *result.relations);
    printRelations("  online poses    ", *result.online_relations);
    printRelations("  raw odometry    ", *result.odometry_relations);
  }
  std::string extra;
  for (const core::PipelineFile& f : result.files) extra += "," + f.name;
  std::printf(
      "outputs: %s/{estimate.tum,estimate_online.tum,metrics.json,map.pgm,map.yaml,"
      "map.png%s}\n",
      out.c_str(), extra.c_str());
  return kExitOk;
}

std::string pipelineList() {
  std::string out;
  for (const std::string& n : core::PipelineRegistry::instance().names()) {
    out += (out.empty() ? "" : ", ") + n;
  }
  return out;
}

// Errors are one line on stderr: a message from a library (MuJoCo, yaml-cpp) may hold newlines.
void printError(const char* what) {
  std::string text = what;
  for (size_t pos = 0; (pos = text.find_first_of("\r\n", pos)) != std::string::npos;) {
    const size_t end = text.find_first_not_of(" \t\r\n", pos);
    text.replace(pos, (end == std::string::npos ? text.size() : end) - pos,
                 end == std::string::npos ? "" : "; ");
  }
  std::fprintf(stderr, "error: %s\n", text.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"slamsim: a deterministic MuJoCo test harness for multi-sensor SLAM"};
  app.require_subcommand(1);

#ifdef SLAMSIM_WITH_SIM
  RunArgs run_args;
  CLI::App* run = app.add_subcommand("run", "run a scenario in lockstep and write its outputs");
  run->add_option("scenario", run_args.scenario,
                  "scenario YAML file, or a shipped scenario's name (see slamsim list)")
      ->required();
  run->add_flag("--force", run_args.force, "replace an existing output directory");
  run->add_option("--out", run_args.out, "output directory")->required();
  run->add_option("--seed", run_args.seed, "override the scenario's seed")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--set", run_args.overrides, "override a key: key.path=value (repeatable)");
  run->add_flag("--record-sensors", run_args.record_sensors,
                "write every sensor stream to DIR/sensors/ (CARMEN log, CSV, PCD, PNG)");

#endif
  harness::DatasetOptions dataset_options;
  std::string matcher;
  bool dataset_force = false;
  std::string dataset_out;
  CLI::App* dataset = app.add_subcommand(
      "dataset", "run a SLAM pipeline on a CARMEN log (.clf or .clf.bz2) without physics");
  dataset->add_option("log", dataset_options.log_path, "CARMEN log")->required();
  dataset->add_option("--relations", dataset_options.relations_path,
                      "ground-truth relations file (t1 t2 x y z roll pitch yaw)");
  dataset->add_option("--pipeline", dataset_options.pipeline,
                      "SLAM pipeline: " + pipelineList() + " (default lidar_odom)");
  dataset->add_option("--set", dataset_options.overrides,
                      "override a key of the pipeline's slam: settings: key=value (repeatable)");
  dataset->add_option("--matcher", matcher,
                      "short for --set matcher=VALUE: icp or correlative (search, then ICP)");
  dataset->add_option("--seed", dataset_options.seed,
                      "seed of the pipeline's random draws (particle filters)");
  dataset->add_option("--out", dataset_out, "output directory")->required();
  dataset->add_flag("--force", dataset_force, "replace an existing output directory");

#ifdef SLAMSIM_WITH_SIM
  app.add_subcommand("list", "list scenarios, worlds and robots");

  harness::ReplayOptions replay_options;
  std::string replay_out;
  bool replay_force = false;
  long long replay_seed = -1;
  CLI::App* replay = app.add_subcommand(
      "replay",
      "hand a recorded run's SLAM inputs (--record-sensors) to a pipeline again, "
      "without physics");
  replay->add_option("dir", replay_options.run_dir, "output directory of a recorded run")
      ->required();
  replay->add_option("--out", replay_out, "output directory")->required();
  replay->add_option("--pipeline", replay_options.pipeline,
                     "SLAM pipeline: " + pipelineList() + " (default: the recorded run's)");
  replay->add_option("--set", replay_options.overrides,
                     "override a key of the pipeline's slam: settings: key=value (repeatable)");
  replay->add_option("--seed", replay_seed, "seed of the pipeline's random draws")
      ->check(CLI::NonNegativeNumber);
  replay->add_flag("--force", replay_force, "replace an existing output directory");

  slamsim::app::ViewArgs view_args;
  CLI::App* view = app.add_subcommand(
      "view",
      "run a scenario in a window: overlays, teleop, and a hand-driven session saved "
      "as a scenario (docs/SANDBOX.md)");
  view->add_option("scenario", view_args.scenario, "scenario YAML file or shipped name")
      ->required();
  view->add_option("--set", view_args.overrides, "override a key: key.path=value (repeatable)");
  view->add_option("--seed", view_args.seed, "override the scenario's seed")
      ->check(CLI::NonNegativeNumber);
  view->add_option("--script", view_args.script,
                   "timed key events to play (TIME press|release|tap KEY, screenshot FILE, quit)");
  view->add_option("--save-session", view_args.save_session,
                   "write the session as a scenario that slamsim run replays");
  view->add_option("--out", view_args.out, "write the session's run outputs here, like run");
  view->add_flag("--force", view_args.force, "replace an existing --out or --save-session");
  view->add_option("--speed", view_args.speed,
                   "simulated seconds per wall second (default 1), or max");
  view->add_option("--width", view_args.width, "window width (px)")->check(CLI::Range(320, 8192));
  view->add_option("--height", view_args.height, "window height (px)")
      ->check(CLI::Range(240, 8192));
  view->add_flag("--paused", view_args.paused, "start paused (Space runs)");
  view->add_flag("--free-camera", view_args.free_camera,
                 "start with the free camera instead of following the robot");
  view->add_option("--screenshot-dir", view_args.screenshot_dir,
                   "where the screenshot key saves slamsim_NNN.png (default .)");

  slamsim::app::SweepArgs sweep_args;
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "run a study (parameters x seeds) on worker processes, resumably, and write results.csv, "
      "summary.csv, plots and report.html");
  sweep->add_option("study", sweep_args.target,
                    "study file or shipped study name; with --vary, a scenario");
  sweep->add_option("--out", sweep_args.out, "sweep folder (resumes what is already there)");
  sweep->add_option("--jobs,-j", sweep_args.jobs, "worker processes (default: number of cores)")
      ->check(CLI::Range(1, 1024));
  sweep->add_option("--vary", sweep_args.vary,
                    "with a scenario: key=v1,v2,... or key=start:stop:step (repeatable)");
  sweep->add_option("--set", sweep_args.overrides,
                    "override a key of every run: key.path=value (repeatable)");
  sweep->add_option("--seeds", sweep_args.seeds, "with --vary: seeds 1..N (default 3)")
      ->check(CLI::Range(1, 100000));
  sweep->add_option("--shard", sweep_args.shard, "run only shard K of N (K/N, from 0)");
  sweep->add_flag("--emit-slurm", sweep_args.emit_slurm,
                  "write DIR/sweep.json and DIR/slurm/sweep.sbatch (a job array of shards)");
  sweep
      ->add_option("--shards", sweep_args.shards,
                   "with --emit-slurm: array tasks (default: one per run, at most 1000)")
      ->check(CLI::Range(1, 1000));
  sweep->add_option("--collect", sweep_args.collect,
                    "merge the finished runs in DIR into results, plots and report");

  std::string world;
  std::string out_stem;
  slamsim::sim::FloorPlanSettings settings;
  CLI::App* floorplan = app.add_subcommand(
      "floorplan", "rasterise a world's MJCF into a ground-truth floor plan (map_server PGM+YAML)");
  floorplan->add_option("world", world, "world name (worlds/<name>/world.xml)")->required();
  floorplan->add_option("--out", out_stem,
                        "output path without extension (default: "
                        "worlds/<name>/floorplan)");
  floorplan->add_option("--resolution", settings.resolution, "cell size in m")
      ->check(CLI::PositiveNumber);
  floorplan->add_option("--height", settings.height, "slice height in m");
  std::string truth_world;
  std::string truth_out;
  double truth_spacing = 0.05;
  CLI::App* truthcloud = app.add_subcommand(
      "truthcloud", "sample a world's surfaces into a point cloud (PCD), the reference of 3D maps");
  truthcloud->add_option("world", truth_world, "world name (worlds/<name>/world.xml)")->required();
  truthcloud->add_option("--out", truth_out, "output PCD file")->required();
  truthcloud->add_option("--spacing", truth_spacing, "grid cell on each face, m (default 0.05)")
      ->check(CLI::Range(0.005, 10.0));
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "error: %s (see slamsim --help)\n", e.what());
    return kExitBadInput;
  }

  try {
    if (!matcher.empty()) dataset_options.overrides.push_back("matcher=" + matcher);
    if (*dataset) return datasetCommand(dataset_options, dataset_out, dataset_force);
#ifdef SLAMSIM_WITH_SIM
    if (*run) return runCommand(run_args);
    if (app.got_subcommand("list")) return listCommand();
    if (*view) return slamsim::app::viewCommand(view_args);
    if (*replay) {
      if (replay_seed >= 0) replay_options.seed = static_cast<std::uint64_t>(replay_seed);
      return replayCommand(replay_options, replay_out, replay_force);
    }
    if (*sweep) return slamsim::app::sweepCommand(sweep_args);
    if (*floorplan) return floorplanCommand(world, out_stem, settings);
    if (*truthcloud) return truthCloudCommand(truth_world, truth_out, truth_spacing);
#endif
  } catch (const slamsim::config::ConfigError& e) {
    printError(e.what());
    return kExitBadInput;
  } catch (const slamsim::core::IoError& e) {
    printError(e.what());
    return kExitBadInput;
  }
#ifdef SLAMSIM_WITH_SIM
  catch (const slamsim::sim::SimError& e) {
    printError(e.what());
    return kExitBadInput;
  }
#endif
  // A safety net, never an abort: whatever input got past the readers' checks still ends in
  // one message and no output (the staging folder is removed as the exception unwinds).
  catch (const std::bad_alloc&) {
    std::fprintf(stderr, "error: out of memory (an input too large for this machine?)\n");
    return kExitBadInput;
  } catch (const std::exception& e) {
    printError(e.what());
    return kExitBadInput;
  }
  return kExitBadInput;
}
