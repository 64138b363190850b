#include "ViewCommand.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "RunSummary.h"
#include "config/ConfigNode.h"
#include "harness/OutputStaging.h"
#include "harness/ScenarioConfig.h"
#include "harness/ScenarioRunner.h"
#include "sim/ResourceLocator.h"
#include "slam_core/io/AtomicFile.h"
#include "viewer/SessionScenario.h"
#include "viewer/ViewerScript.h"
#include "viewer/ViewerSession.h"

namespace slamsim::app {

namespace {

double parseSpeed(const std::string& text) {
  if (text == "max") return 0.0;
  try {
    size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size() && v > 0.0 && v <= 64.0) return v;
  } catch (const std::exception&) {
  }
  throw config::ConfigError("--speed: '" + text +
                            "' is neither a factor in (0, 64] nor 'max' (as fast as it goes)");
}

// Refused before the window opens, so a bad path costs no session.
void checkSessionPath(const std::string& path, bool force) {
  if (path.empty()) return;
  const std::filesystem::path p(path);
  const std::filesystem::path dir = p.has_parent_path() ? p.parent_path() : ".";
  if (!std::filesystem::is_directory(dir)) {
    throw config::ConfigError("--save-session: no directory " + dir.string() + " for " + path);
  }
  if (std::filesystem::exists(p) && !force) {
    throw config::ConfigError("--save-session: " + path + " exists (--force replaces it)");
  }
}

}  // namespace

int viewCommand(const ViewArgs& args) {
  const sim::ResourceLocator resources;
  std::vector<std::string> overrides = args.overrides;
  if (args.seed >= 0) overrides.push_back("seed=" + std::to_string(args.seed));
  const std::string path = resources.scenarioPath(args.scenario);
  const config::ConfigNode root = config::ConfigNode::loadFile(path, overrides);
  const harness::ScenarioConfig config = harness::loadScenario(root, path, resources);

  viewer::ViewerOptions options;
  options.speed = parseSpeed(args.speed);
  options.width = args.width;
  options.height = args.height;
  options.paused = args.paused;
  options.follow = !args.free_camera;
  options.screenshot_dir = args.screenshot_dir;
  std::optional<viewer::ViewerScript> script;
  if (!args.script.empty()) {
    try {
      script = viewer::ViewerScript::load(args.script);
    } catch (const std::invalid_argument& e) {
      throw config::ConfigError(e.what());
    }
    options.script = &*script;
  }
  checkSessionPath(args.save_session, args.force);
  std::optional<harness::OutputStaging> staging;
  if (!args.out.empty()) staging.emplace(args.out, args.force);

  viewer::ViewerSession session(config, options);
  viewer::SessionEnd end = session.run();
  harness::evaluateExpectations(config, end.result);
  if (staging) {
    harness::writeRunOutputs(staging->path(), config, end.result);
    staging->commit();
  }
  if (!args.save_session.empty()) {
    viewer::Session saved;
    saved.scenario = &root;
    saved.config = &config;
    saved.duration = end.duration;
    saved.commands = end.commands;
    saved.result = &end.result;
    core::writeFileAtomically(args.save_session, viewer::sessionScenarioYaml(saved));
    std::printf(
        "session: %zu drive commands over %.3f s -> %s (replay: slamsim run %s --out DIR)\n",
        end.commands.size(), end.duration, args.save_session.c_str(), args.save_session.c_str());
  }
  printRunSummary(config, end.result, args.out.empty() ? "(not written)" : args.out, false);
  const double fps =
      session.frameWallTime() > 0.0 ? session.frames() / session.frameWallTime() : 0.0;
  std::printf("viewer: %ld frames, %.1f frames per second of drawing\n", session.frames(), fps);
  return 0;
}

}  // namespace slamsim::app
