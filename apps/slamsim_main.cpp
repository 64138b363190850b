// The slamsim command line: run scenarios, list resources, generate floor plans.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "config/ConfigNode.h"
#include "harness/dataset/DatasetRun.h"
#include "harness/dataset/MatcherOption.h"
#include "harness/outputs/OutputStaging.h"
#include "harness/report/ProgressMeter.h"
#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/MapServerFormat.h"
#include "slam_core/io/PcdFile.h"
#include "slam_core/pipelines/PipelineRegistry.h"
#ifdef SLAMSIM_WITH_SIM
#include "RunSummary.h"
#include "SweepCommand.h"
#include "ViewCommand.h"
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

struct ReplayArgs {
  harness::ReplayOptions options;
  std::string out;
  bool force = false;
  long long seed = -1;  // -1: the recorded run's seed (options.seed is unsigned)
};

// A recorded run's SLAM inputs through a pipeline again, without physics.
int replayCommand(ReplayArgs& args) {
  if (args.seed >= 0) args.options.seed = static_cast<std::uint64_t>(args.seed);
  const harness::ReplayOptions& options = args.options;
  const std::string& out = args.out;
  const sim::ResourceLocator resources;
  harness::OutputStaging staging(out, args.force);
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
  std::printf("%s: translation %.4f +- %.4f m, rotation %.3f +- %.3f deg\n", label, r.trans_mean,
              r.trans_std, r.rot_mean * 180 / M_PI, r.rot_std * 180 / M_PI);
}

struct DatasetArgs {
  harness::DatasetOptions options;
  std::string out;
  bool force = false;
};

// The pipeline on the log, with a bar on stderr when it is a terminal: a run on Intel takes
// minutes. Elsewhere (scripts, CI logs, the tests that read stderr) nothing is drawn.
harness::DatasetResult runDatasetShowingProgress(harness::DatasetOptions options) {
  std::optional<harness::ProgressMeter> meter;
  if (::isatty(STDERR_FILENO) != 0) {
    meter.emplace(stderr, true);
    options.progress = [&meter](double done, double total) {
      meter->update(done, total, "s of data");
    };
  }
  try {
    harness::DatasetResult result = harness::runDataset(options);
    if (meter) meter->finish();
    return result;
  } catch (...) {
    if (meter) meter->finish();  // the error message starts a line of its own
    throw;
  }
}

int datasetCommand(const DatasetArgs& args) {
  const harness::DatasetOptions& options = args.options;
  const std::string& out = args.out;
  harness::OutputStaging staging(out, args.force);
  const harness::DatasetResult result = runDatasetShowingProgress(options);
  harness::writeDatasetOutputs(staging.path(), options, result);
  staging.commit();
  std::printf("%s: %d scans, %.0f s of data in %.2f s wall (%.0fx real time), pipeline %s\n",
              options.log_path.c_str(), result.scans, result.data_duration, result.wall_time,
              result.wall_time > 0 ? result.data_duration / result.wall_time : 0.0,
              options.pipeline.c_str());
  if (result.relations) {
    std::printf("relations %s\n", result.relationsSummary(options).c_str());
    printRelations("  final trajectory", *result.relations);
    printRelations("  online poses    ", *result.online_relations);
    printRelations("  raw odometry    ", *result.odometry_relations);
  }
  std::string extra;
  for (const core::PipelineFile& f : result.files) extra += "," + f.name;
  std::printf(
      "outputs: %s/{estimate.tum,estimate_online.tum,metrics.json,map.pgm,map.yaml,"
      "map.png,report.html%s}\n",
      out.c_str(), extra.c_str());
  return kExitOk;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string pipelineList() { return joined(core::PipelineRegistry::instance().names()); }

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

#ifdef SLAMSIM_WITH_SIM
CLI::App* addRunCommand(CLI::App& cli, RunArgs& args) {
  CLI::App* run = cli.add_subcommand("run", "run a scenario in lockstep and write its outputs");
  run->add_option("scenario", args.scenario,
                  "scenario YAML file, or a shipped scenario's name (see slamsim list)")
      ->required();
  run->add_flag("--force", args.force, "replace an existing output directory");
  run->add_option("--out", args.out, "output directory")->required();
  run->add_option("--seed", args.seed, "override the scenario's seed")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--set", args.overrides, "override a key: key.path=value (repeatable)");
  run->add_flag("--record-sensors", args.record_sensors,
                "write every sensor stream to DIR/sensors/ (CARMEN log, CSV, PCD, PNG)");
  return run;
}
#endif

CLI::App* addDatasetCommand(CLI::App& cli, DatasetArgs& args) {
  CLI::App* dataset = cli.add_subcommand(
      "dataset", "run a SLAM pipeline on a CARMEN log (.clf or .clf.bz2) without physics");
  dataset->add_option("log", args.options.log_path, "CARMEN log")->required();
  dataset->add_option("--relations", args.options.relations_path,
                      "ground-truth relations file (t1 t2 x y z roll pitch yaw)");
  dataset->add_option("--pipeline", args.options.pipeline,
                      "SLAM pipeline: " + pipelineList() + " (default lidar_odom)");
  dataset->add_option("--set", args.options.overrides,
                      "override a key of the pipeline's slam: settings: key=value (repeatable)");
  dataset->add_option("--matcher", args.options.matcher,
                      "the pipeline's scan matcher: icp or correlative (search, then ICP); for " +
                          joined(harness::pipelinesWithMatcher()));
  dataset->add_option("--stamp-tolerance", args.options.stamp_tolerance,
                      "seconds a relation's stamp may be from the scan stamp it names; the "
                      "nearest scan wins (default 0.001)");
  dataset->add_option("--min-relations-used", args.options.min_relations_used,
                      "refuse to score (exit 2) when a smaller fraction of the relations file "
                      "names scans of the log (default 0.9)");
  dataset->add_option("--seed", args.options.seed,
                      "seed of the pipeline's random draws (particle filters)");
  dataset->add_option("--out", args.out, "output directory")->required();
  dataset->add_flag("--force", args.force, "replace an existing output directory");
  return dataset;
}

#ifdef SLAMSIM_WITH_SIM
CLI::App* addReplayCommand(CLI::App& cli, ReplayArgs& args) {
  CLI::App* replay = cli.add_subcommand(
      "replay",
      "hand a recorded run's SLAM inputs (--record-sensors) to a pipeline again, "
      "without physics");
  replay->add_option("dir", args.options.run_dir, "output directory of a recorded run")->required();
  replay->add_option("--out", args.out, "output directory")->required();
  replay->add_option("--pipeline", args.options.pipeline,
                     "SLAM pipeline: " + pipelineList() + " (default: the recorded run's)");
  replay->add_option("--set", args.options.overrides,
                     "override a key of the pipeline's slam: settings: key=value (repeatable)");
  replay->add_option("--seed", args.seed, "seed of the pipeline's random draws")
      ->check(CLI::NonNegativeNumber);
  replay->add_flag("--force", args.force, "replace an existing output directory");
  return replay;
}

CLI::App* addViewCommand(CLI::App& cli, slamsim::app::ViewArgs& args) {
  CLI::App* view = cli.add_subcommand(
      "view",
      "run a scenario in a window: overlays, teleop, and a hand-driven session saved "
      "as a scenario (docs/SANDBOX.md)");
  view->add_option("scenario", args.scenario, "scenario YAML file or shipped name")->required();
  view->add_option("--set", args.overrides, "override a key: key.path=value (repeatable)");
  view->add_option("--seed", args.seed, "override the scenario's seed")
      ->check(CLI::NonNegativeNumber);
  view->add_option("--script", args.script,
                   "timed key events to play (TIME press|release|tap KEY, screenshot FILE, quit)");
  view->add_option("--save-session", args.save_session,
                   "write the session as a scenario that slamsim run replays");
  view->add_option("--out", args.out, "write the session's run outputs here, like run");
  view->add_flag("--force", args.force, "replace an existing --out or --save-session");
  view->add_option("--speed", args.speed, "simulated seconds per wall second (default 1), or max");
  view->add_option("--width", args.width, "window width (px)")->check(CLI::Range(320, 8192));
  view->add_option("--height", args.height, "window height (px)")->check(CLI::Range(240, 8192));
  view->add_flag("--paused", args.paused, "start paused (Space runs)");
  view->add_flag("--free-camera", args.free_camera,
                 "start with the free camera instead of following the robot");
  view->add_option("--screenshot-dir", args.screenshot_dir,
                   "where the screenshot key saves slamsim_NNN.png (default .)");
  return view;
}

CLI::App* addSweepCommand(CLI::App& cli, slamsim::app::SweepArgs& args) {
  CLI::App* sweep = cli.add_subcommand(
      "sweep",
      "run a study (parameters x seeds) on worker processes, resumably, and write results.csv, "
      "summary.csv, plots and report.html");
  sweep->add_option("study", args.target,
                    "study file or shipped study name; with --vary, a scenario");
  sweep->add_option("--out", args.out, "sweep folder (resumes what is already there)");
  sweep->add_option("--jobs,-j", args.jobs, "worker processes (default: number of cores)")
      ->check(CLI::Range(1, 1024));
  sweep->add_option("--vary", args.vary,
                    "with a scenario: key=v1,v2,... or key=start:stop:step (repeatable)");
  sweep->add_option("--set", args.overrides,
                    "override a key of every run: key.path=value (repeatable)");
  sweep->add_option("--seeds", args.seeds, "with --vary: seeds 1..N (default 3)")
      ->check(CLI::Range(1, 100000));
  sweep->add_option("--shard", args.shard, "run only shard K of N (K/N, from 0)");
  sweep->add_flag("--emit-slurm", args.emit_slurm,
                  "write DIR/sweep.json and DIR/slurm/sweep.sbatch (a job array of shards)");
  sweep
      ->add_option("--shards", args.shards,
                   "with --emit-slurm: array tasks (default: one per run, at most 1000)")
      ->check(CLI::Range(1, 1000));
  sweep->add_option("--collect", args.collect,
                    "merge the finished runs in DIR into results, plots and report");
  return sweep;
}

struct FloorplanArgs {
  std::string world;
  std::string out_stem;
  sim::FloorPlanSettings settings;
};

CLI::App* addFloorplanCommand(CLI::App& cli, FloorplanArgs& args) {
  CLI::App* floorplan = cli.add_subcommand(
      "floorplan", "rasterise a world's MJCF into a ground-truth floor plan (map_server PGM+YAML)");
  floorplan->add_option("world", args.world, "world name (worlds/<name>/world.xml)")->required();
  floorplan->add_option("--out", args.out_stem,
                        "output path without extension (default: "
                        "worlds/<name>/floorplan)");
  floorplan->add_option("--resolution", args.settings.resolution, "cell size in m")
      ->check(CLI::PositiveNumber);
  floorplan->add_option("--height", args.settings.height, "slice height in m");
  return floorplan;
}

struct TruthCloudArgs {
  std::string world;
  std::string out;
  double spacing = 0.05;
};

CLI::App* addTruthCloudCommand(CLI::App& cli, TruthCloudArgs& args) {
  CLI::App* truthcloud = cli.add_subcommand(
      "truthcloud", "sample a world's surfaces into a point cloud (PCD), the reference of 3D maps");
  truthcloud->add_option("world", args.world, "world name (worlds/<name>/world.xml)")->required();
  truthcloud->add_option("--out", args.out, "output PCD file")->required();
  truthcloud->add_option("--spacing", args.spacing, "grid cell on each face, m (default 0.05)")
      ->check(CLI::Range(0.005, 10.0));
  return truthcloud;
}
#endif  // SLAMSIM_WITH_SIM

// Every subcommand's arguments, which CLI11 fills in place, and the subcommand that holds them.
struct Commands {
  DatasetArgs dataset_args;
  CLI::App* dataset = nullptr;
#ifdef SLAMSIM_WITH_SIM
  RunArgs run_args;
  CLI::App* run = nullptr;
  ReplayArgs replay_args;
  CLI::App* replay = nullptr;
  slamsim::app::ViewArgs view_args;
  CLI::App* view = nullptr;
  slamsim::app::SweepArgs sweep_args;
  CLI::App* sweep = nullptr;
  FloorplanArgs floorplan_args;
  CLI::App* floorplan = nullptr;
  TruthCloudArgs truth_args;
  CLI::App* truthcloud = nullptr;
#endif
};

// In the order `slamsim --help` lists them.
void addCommands(CLI::App& cli, Commands& commands) {
#ifdef SLAMSIM_WITH_SIM
  commands.run = addRunCommand(cli, commands.run_args);
#endif
  commands.dataset = addDatasetCommand(cli, commands.dataset_args);
#ifdef SLAMSIM_WITH_SIM
  cli.add_subcommand("list", "list scenarios, worlds and robots");
  commands.replay = addReplayCommand(cli, commands.replay_args);
  commands.view = addViewCommand(cli, commands.view_args);
  commands.sweep = addSweepCommand(cli, commands.sweep_args);
  commands.floorplan = addFloorplanCommand(cli, commands.floorplan_args);
  commands.truthcloud = addTruthCloudCommand(cli, commands.truth_args);
#endif
}

// The exit code when the command line asked for help or does not parse; nothing when it parsed.
std::optional<int> parseCommandLine(CLI::App& cli, int argc, char** argv) {
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "error: %s (see slamsim --help)\n", e.what());
    return kExitBadInput;
  }
  return std::nullopt;
}

int runChosenCommand(const CLI::App& cli, Commands& commands) {
  if (*commands.dataset) return datasetCommand(commands.dataset_args);
#ifdef SLAMSIM_WITH_SIM
  if (*commands.run) return runCommand(commands.run_args);
  if (cli.got_subcommand("list")) return listCommand();
  if (*commands.view) return slamsim::app::viewCommand(commands.view_args);
  if (*commands.replay) return replayCommand(commands.replay_args);
  if (*commands.sweep) return slamsim::app::sweepCommand(commands.sweep_args);
  if (*commands.floorplan) {
    const FloorplanArgs& a = commands.floorplan_args;
    return floorplanCommand(a.world, a.out_stem, a.settings);
  }
  if (*commands.truthcloud) {
    const TruthCloudArgs& a = commands.truth_args;
    return truthCloudCommand(a.world, a.out, a.spacing);
  }
#else
  (void)cli;
#endif
  return kExitBadInput;
}

int runReportingErrors(const CLI::App& cli, Commands& commands) {
  try {
    return runChosenCommand(cli, commands);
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
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"slamsim: a deterministic MuJoCo test harness for multi-sensor SLAM"};
  cli.require_subcommand(1);
  Commands commands;
  addCommands(cli, commands);
  if (const std::optional<int> exit_code = parseCommandLine(cli, argc, argv)) return *exit_code;
  return runReportingErrors(cli, commands);
}
