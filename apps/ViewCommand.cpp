#include "ViewCommand.h"

#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "RunSummary.h"
#include "config/ConfigNode.h"
#include "harness/outputs/OutputStaging.h"
#include "harness/run/ScenarioRunner.h"
#include "harness/scenario/ScenarioConfig.h"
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

std::filesystem::path parentOf(const std::string& file) {
  const std::filesystem::path p(file);
  return p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
}

// Everything a session will write is checked before the window opens, so a bad path costs no
// session: the session file's folder (and that the file is not there yet), the screenshot
// folder, and the folder of every screenshot the script takes.
void checkPaths(const ViewArgs& args, const viewer::ViewerScript* script) {
  if (!args.save_session.empty()) {
    if (!std::filesystem::is_directory(parentOf(args.save_session))) {
      throw config::ConfigError("--save-session: no directory " +
                                parentOf(args.save_session).string() + " for " + args.save_session);
    }
    if (std::filesystem::is_directory(args.save_session)) {
      throw config::ConfigError("--save-session: " + args.save_session + " is a directory");
    }
    if (std::filesystem::exists(args.save_session) && !args.force) {
      throw config::ConfigError("--save-session: " + args.save_session +
                                " exists (--force replaces it)");
    }
  }
  if (!std::filesystem::is_directory(args.screenshot_dir)) {
    throw config::ConfigError("--screenshot-dir: no directory " + args.screenshot_dir);
  }
  if (!script) return;
  for (const viewer::ScriptEvent& e : script->events()) {
    if (e.kind == viewer::ScriptEvent::Kind::kScreenshot &&
        !std::filesystem::is_directory(parentOf(e.file))) {
      throw config::ConfigError(args.script + ":" + std::to_string(e.line) + ": no directory " +
                                parentOf(e.file).string() + " for " + e.file);
    }
  }
}

viewer::ViewerOptions viewerOptions(const ViewArgs& args, const viewer::ViewerScript* script) {
  viewer::ViewerOptions options;
  options.speed = parseSpeed(args.speed);
  options.width = args.width;
  options.height = args.height;
  options.paused = args.paused;
  options.follow = !args.free_camera;
  options.screenshot_dir = args.screenshot_dir;
  options.script = script;
  return options;
}

std::optional<viewer::ViewerScript> loadScript(const std::string& path) {
  if (path.empty()) return std::nullopt;
  try {
    return viewer::ViewerScript::load(path);
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(e.what());
  }
}

// The session file first, then the run's outputs: a failed write leaves neither behind.
void writeSession(const ViewArgs& args, const config::ConfigNode& root,
                  const harness::ScenarioConfig& config, const viewer::SessionEnd& end,
                  std::optional<harness::OutputStaging>& staging) {
  if (!args.save_session.empty()) {
    viewer::Session saved;
    saved.scenario = &root;
    saved.config = &config;
    saved.duration = end.duration;
    saved.commands = end.commands;
    saved.result = &end.result;
    core::writeFileAtomically(args.save_session, viewer::sessionScenarioYaml(saved));
  }
  if (staging) {
    harness::writeRunOutputs(staging->path(), config, end.result);
    staging->commit();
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
  const std::optional<viewer::ViewerScript> script = loadScript(args.script);
  const viewer::ViewerScript* script_ptr = script ? &*script : nullptr;
  checkPaths(args, script_ptr);
  const viewer::ViewerOptions options = viewerOptions(args, script_ptr);
  std::optional<harness::OutputStaging> staging;
  if (!args.out.empty()) staging.emplace(args.out, args.force);

  viewer::ViewerSession session(config, options);
  viewer::SessionEnd end = session.run();
  harness::evaluateExpectations(config, end.result);
  writeSession(args, root, config, end, staging);

  if (!args.save_session.empty()) {
    std::printf(
        "session: %zu drive commands over %.3f s -> %s (replay: slamsim run %s --out DIR)\n",
        end.commands.size(), end.duration, args.save_session.c_str(), args.save_session.c_str());
  }
  printRunSummary(config, end.result, args.out.empty() ? "(not written)" : args.out, false);
  const double fps =
      session.frameWallTime() > 0.0 ? session.frames() / session.frameWallTime() : 0.0;
  std::printf("viewer: %ld frames, %.1f frames per second of drawing\n", session.frames(), fps);
  return end.result.allExpectationsPassed() ? 0 : 1;
}

}  // namespace slamsim::app
