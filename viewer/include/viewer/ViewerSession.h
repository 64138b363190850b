#pragma once

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "config/ConfigNode.h"
#include "harness/run/LiveRun.h"
#include "harness/scenario/ScenarioConfig.h"
#include "viewer/OverlayScene.h"
#include "viewer/TeleopInput.h"
#include "viewer/ViewerScript.h"
#include "viewer/ViewerWindow.h"

namespace slamsim::viewer {

struct ViewerOptions {
  int width = 1280;
  int height = 720;
  double speed = 1.0;                    // simulated seconds per wall second; 0: as fast as it goes
  bool follow = true;                    // start with the camera following the robot
  bool paused = false;                   // start paused
  const ViewerScript* script = nullptr;  // timed key events instead of (or beside) a person
  std::string screenshot_dir = ".";      // where the screenshot key saves its PNGs
};

// What a session ended with: the run's result and the commands it was driven by.
struct SessionEnd {
  harness::RunResult result;
  double duration = 0.0;  // s simulated
  std::vector<sim::TimedTwist> commands;
};

// `slamsim view`: one scenario run in a window. Each frame polls the keys (and the script),
// advances the run by as many steps as the speed asks (stopping at a script event's time, so
// scripted input lands on the same step every time), appends the overlays and renders. The run
// is the same LiveRun `slamsim run` drives: the window only looks at it, so the outputs are
// the same unless the robot is driven by hand.
class ViewerSession {
 public:
  ViewerSession(const harness::ScenarioConfig& config, const ViewerOptions& options);
  ~ViewerSession();

  // Runs until the window is closed, Escape, or the script's quit; then ends the run.
  SessionEnd run();

  // Frames drawn and their wall time, for the frame rate.
  long frames() const { return frames_; }
  double frameWallTime() const { return frame_wall_; }

 private:
  void startRun();
  void handleKey(int key, bool pressed);
  void handleSessionKey(int key);
  void applyScriptEvents();
  void updateTeleop();
  std::int64_t stepsToNextEvent() const;
  void advanceFrame(double wall_dt);
  void drawFrame();
  FrameText frameText() const;
  void screenshot(const std::string& path);

  const harness::ScenarioConfig& config_;
  ViewerOptions options_;
  harness::RunOptions run_options_;
  std::unique_ptr<harness::LiveRun> run_;
  std::unique_ptr<ViewerWindow> window_;
  TeleopInput teleop_;
  ScriptCursor script_;
  std::set<int> held_;
  OverlaySet overlays_;
  PipelineSnapshot snapshot_;
  bool paused_ = false;
  bool step_once_ = false;
  bool help_ = false;
  bool quit_ = false;
  double speed_;
  double sim_budget_ = 0.0;  // s of simulated time owed to real-time pacing
  double measured_rtf_ = 0.0;
  std::vector<std::string> pending_screenshots_;
  long frames_ = 0;
  double frame_wall_ = 0.0;
  int screenshot_count_ = 0;
};

}  // namespace slamsim::viewer
