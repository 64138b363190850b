#include "viewer/ViewerSession.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <thread>
#include <utility>

#include "sensors_sim/RgbdCamera.h"
#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/PngImage.h"

namespace slamsim::viewer {

namespace {

using Clock = std::chrono::steady_clock;

// Geoms the overlays may add beyond the model's own: a 2D scan, a thinned 3D scan, the
// trajectories and particles.
constexpr int kOverlayGeoms = 16000;
// How often (simulated time) the pipeline's map, trajectory and particles are fetched again.
constexpr double kSnapshotPeriod = 0.5;  // s
// A frame of "as fast as it goes" simulates for this long before drawing.
constexpr double kFastFrameWall = 0.04;  // s
constexpr double kMaxFrameRate = 60.0;   // frames per second, paced modes
constexpr double kMinSpeed = 1.0 / 16.0, kMaxSpeed = 64.0;
constexpr int kMapPanelSize = 260;  // px

std::string number(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

const char* kHelpKeys =
    "W S / Up Down\nA D\nQ E / Left Right\nX\nSpace\n.\n+ -\n0\nBackspace\nC\nL\nP / F12\n"
    "1 2 3 4\n5 6 7 8\nH / F1\nEsc\nMouse\n";
const char* kHelpActions =
    "drive forward / back\nstrafe left / right\nturn left / right\nstop (hand drive)\n"
    "pause\nsingle step (one control period)\nspeed x2 / /2\nas fast as it goes / real time\n"
    "reset the run\nfollow the robot / free camera\nshadows\nscreenshot\n"
    "2D scan, 3D scan, truth, estimate\nmap panel, particles, loop closures, sight line\n"
    "this help\nquit\nleft orbit, right pan, wheel zoom (shift: horizontal)\n";

// The overlay a number key shows or hides, or none.
bool* overlayOfKey(OverlaySet& overlays, int key) {
  static constexpr std::pair<int, bool OverlaySet::*> kOverlayKeys[] = {
      {GLFW_KEY_1, &OverlaySet::lidar2d},       {GLFW_KEY_2, &OverlaySet::lidar3d},
      {GLFW_KEY_3, &OverlaySet::truth},         {GLFW_KEY_4, &OverlaySet::estimate},
      {GLFW_KEY_5, &OverlaySet::map},           {GLFW_KEY_6, &OverlaySet::particles},
      {GLFW_KEY_7, &OverlaySet::loop_closures}, {GLFW_KEY_8, &OverlaySet::total_station}};
  for (const auto& [overlay_key, shown] : kOverlayKeys) {
    if (overlay_key == key) return &(overlays.*shown);
  }
  return nullptr;
}

// The speed a speed key sets (0: as fast as it goes), or none for other keys.
std::optional<double> speedAfterKey(int key, double speed) {
  switch (key) {
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD:
      return std::min(kMaxSpeed, speed > 0.0 ? 2.0 * speed : 1.0);
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT:
      return std::max(kMinSpeed, speed > 0.0 ? 0.5 * speed : 1.0);
    case GLFW_KEY_0:
      return speed > 0.0 ? 0.0 : 1.0;
    default:
      return std::nullopt;
  }
}

// Whether the scenario's RGB-D camera renders colour, through an EGL context of its own beside
// the window's.
bool colourCamera(const harness::SensorsConfig& sensors) {
  const auto* camera = sensors.find<sensors::RgbdConfig>("rgbd");
  return camera != nullptr && camera->color;
}

}  // namespace

ViewerSession::ViewerSession(const harness::ScenarioConfig& config, const ViewerOptions& options)
    : config_(config),
      options_(options),
      teleop_(config.route.speed, config.route.yaw_rate),
      script_(options.script),
      paused_(options.paused),
      speed_(options.speed) {
  run_options_.live_view = true;
}

ViewerSession::~ViewerSession() = default;

void ViewerSession::startRun() {
  // The old run goes first: its RGB-D camera's context must be gone before a new one is made.
  run_.reset();
  run_ = std::make_unique<harness::LiveRun>(config_, run_options_);
  snapshot_ = PipelineSnapshot{};
  sim_budget_ = 0.0;
}

SessionEnd ViewerSession::run() {
  startRun();
  window_ = std::make_unique<ViewerWindow>(run_->liveScene().model(), options_.width,
                                           options_.height, "slamsim view: " + config_.name,
                                           kOverlayGeoms, colourCamera(config_.sensors));
  if (options_.follow) window_->follow(run_->liveScene().baseBody());
  Clock::time_point last = Clock::now();
  Clock::time_point rtf_since = last;
  double rtf_sim_since = 0.0;
  while (true) {
    for (const KeyEvent& e : window_->pollKeys()) handleKey(e.key, e.pressed);
    if (window_->closeRequested()) quit_ = true;
    applyScriptEvents();
    // A script stands in for the person: once it has nothing left and the run is over, the
    // session is too (so an unattended session cannot hang).
    if (script_.active() && script_.nextTime() < 0.0 && run_->reachedEnd()) quit_ = true;
    updateTeleop();
    const Clock::time_point frame_start = Clock::now();
    drawFrame();
    for (const std::string& path : pending_screenshots_) screenshot(path);
    pending_screenshots_.clear();
    window_->present();
    ++frames_;
    frame_wall_ += seconds(Clock::now() - frame_start);
    if (quit_) break;
    // Paced modes draw at most kMaxFrameRate frames a second (without vsync a fast GPU would
    // spin a core drawing frames nobody sees); "as fast as it goes" only simulates more.
    const double frame_time = seconds(Clock::now() - frame_start);
    if ((speed_ > 0.0 || paused_) && frame_time < 1.0 / kMaxFrameRate) {
      std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / kMaxFrameRate - frame_time));
    }
    const Clock::time_point now = Clock::now();
    const double wall_dt = std::min(seconds(now - last), 0.1);
    last = now;
    const double sim_before = run_->time();
    advanceFrame(wall_dt);
    if (run_->time() < sim_before) rtf_sim_since = run_->time();  // reset
    if (seconds(now - rtf_since) >= 1.0) {
      measured_rtf_ = (run_->time() - rtf_sim_since) / seconds(now - rtf_since);
      rtf_since = now;
      rtf_sim_since = run_->time();
    }
  }
  SessionEnd end;
  end.duration = run_->time();
  end.commands = run_->driveLog();
  end.result = run_->finish();
  return end;
}

void ViewerSession::handleKey(int key, bool pressed) {
  if (!pressed) {
    held_.erase(key);
    return;
  }
  held_.insert(key);
  if (bool* shown = overlayOfKey(overlays_, key)) {
    *shown = !*shown;
  } else if (const std::optional<double> speed = speedAfterKey(key, speed_)) {
    speed_ = *speed;
  } else {
    handleSessionKey(key);
  }
}

void ViewerSession::handleSessionKey(int key) {
  switch (key) {
    case GLFW_KEY_SPACE:
      paused_ = !paused_;
      break;
    case GLFW_KEY_PERIOD:
      step_once_ = true;
      paused_ = true;
      break;
    case GLFW_KEY_BACKSPACE:
      startRun();
      window_->attach(run_->liveScene().model());
      if (window_->following()) window_->follow(run_->liveScene().baseBody());
      break;
    case GLFW_KEY_C:
      if (window_->following()) {
        window_->freeCamera();
      } else {
        window_->follow(run_->liveScene().baseBody());
      }
      break;
    case GLFW_KEY_P:
    case GLFW_KEY_F12: {
      char name[64];
      std::snprintf(name, sizeof name, "slamsim_%03d.png", ++screenshot_count_);
      pending_screenshots_.push_back(options_.screenshot_dir + "/" + name);
      break;
    }
    case GLFW_KEY_H:
    case GLFW_KEY_F1:
      help_ = !help_;
      break;
    case GLFW_KEY_ESCAPE:
      quit_ = true;
      break;
    case GLFW_KEY_X:
      run_->takeOver({});
      break;
    case GLFW_KEY_L:
      window_->toggleShadows();
      break;
    default:
      break;
  }
}

// Script events due now, in their order; at the run's end, all that are left (a "quit" after
// the end ends the session there).
void ViewerSession::applyScriptEvents() {
  const double now = run_->reachedEnd() ? std::numeric_limits<double>::infinity() : run_->time();
  for (const ScriptEvent& e : script_.due(now)) {
    switch (e.kind) {
      case ScriptEvent::Kind::kPress:
        handleKey(e.key, true);
        break;
      case ScriptEvent::Kind::kRelease:
        handleKey(e.key, false);
        break;
      case ScriptEvent::Kind::kTap:
        handleKey(e.key, true);
        handleKey(e.key, false);
        break;
      case ScriptEvent::Kind::kScreenshot:
        // Drawn now, so that it shows what the events before it did and not those after.
        updateTeleop();
        drawFrame();
        screenshot(e.file);
        break;
      case ScriptEvent::Kind::kQuit:
        quit_ = true;
        break;
    }
  }
}

void ViewerSession::updateTeleop() {
  const auto held = [this](int a, int b) { return held_.count(a) > 0 || held_.count(b) > 0; };
  TeleopKeys keys;
  keys.forward = held(GLFW_KEY_W, GLFW_KEY_UP);
  keys.backward = held(GLFW_KEY_S, GLFW_KEY_DOWN);
  keys.left = held(GLFW_KEY_A, GLFW_KEY_A);
  keys.right = held(GLFW_KEY_D, GLFW_KEY_D);
  keys.turn_left = held(GLFW_KEY_Q, GLFW_KEY_LEFT);
  keys.turn_right = held(GLFW_KEY_E, GLFW_KEY_RIGHT);
  // A script stands in for every input, so a stray gamepad cannot change a scripted session.
  const std::optional<GamepadAxes> pad = script_.active() ? std::nullopt : window_->gamepad();
  if (const std::optional<core::Twist2> twist = teleop_.twist(keys, pad)) {
    run_->takeOver(*twist);
  } else if (run_->takenOver()) {
    run_->takeOver({});  // keys released after taking over: stand still
  }
}

// Steps until the next script event, so that it lands on its own step whatever the frame rate.
std::int64_t ViewerSession::stepsToNextEvent() const {
  const double next = script_.nextTime();
  if (next < 0.0) return std::numeric_limits<std::int64_t>::max();
  const double dt = config_.physics.dt;
  return std::max<std::int64_t>(
      0, static_cast<std::int64_t>(std::ceil((next - run_->time()) / dt - 1e-6)));
}

void ViewerSession::advanceFrame(double wall_dt) {
  if (run_->reachedEnd()) return;
  std::int64_t limit = stepsToNextEvent();
  if (paused_) {
    if (step_once_) run_->advance(std::min(limit, run_->stepsFor(1.0 / config_.control_rate)));
    step_once_ = false;
    return;
  }
  if (speed_ > 0.0) {
    // Real time times the speed; a slow frame owes at most a quarter second of catching up.
    sim_budget_ = std::min(sim_budget_ + wall_dt * speed_, 0.25 * std::max(1.0, speed_));
    const std::int64_t steps =
        std::min(limit, static_cast<std::int64_t>(sim_budget_ / config_.physics.dt));
    sim_budget_ -= static_cast<double>(steps) * config_.physics.dt;
    run_->advance(steps);
    return;
  }
  const Clock::time_point start = Clock::now();
  const std::int64_t chunk = std::max<std::int64_t>(1, run_->stepsFor(0.01));
  while (limit > 0 && !run_->reachedEnd() && seconds(Clock::now() - start) < kFastFrameWall) {
    const std::int64_t n = std::min(chunk, limit);
    run_->advance(n);
    limit -= n;
  }
}

void ViewerSession::drawFrame() {
  const core::SlamPipeline* pipeline = run_->pipeline();
  if (pipeline && (snapshot_.time < 0.0 || run_->time() - snapshot_.time >= kSnapshotPeriod ||
                   run_->time() < snapshot_.time)) {
    snapshot_ = snapshotPipeline(*pipeline, run_->time(), overlays_.map);
  }
  const sim::Scene& scene = run_->liveScene();
  mjvScene& visual = window_->beginFrame(scene.model(), scene.data());
  addOverlays(*run_, snapshot_, overlays_, visual);
  window_->render(frameText());
}

FrameText ViewerSession::frameText() const {
  FrameText text;
  std::string speed = speed_ > 0.0 ? "x" + number("%g", speed_) : "as fast as it goes";
  speed += paused_ ? ", paused" : run_->reachedEnd() ? ", at the end" : "";
  if (measured_rtf_ > 0.0) speed += number(" (%.2fx real time)", measured_rtf_);
  std::string error = "-";
  const std::vector<core::PoseEstimate>& online = run_->onlineEstimates();
  const std::vector<core::StampedPose3>& truth = run_->groundTruth();
  if (!online.empty() && !truth.empty()) {
    // The truth sample nearest the last estimate's time.
    const double t = online.back().time;
    auto it = std::lower_bound(truth.begin(), truth.end(), t,
                               [](const core::StampedPose3& p, double v) { return p.time < v; });
    if (it == truth.end()) --it;
    error = number("%.3f m", std::hypot(online.back().pose.x - it->position.x(),
                                        online.back().pose.y - it->position.y()));
  }
  std::string pipeline = config_.slam ? config_.slam->name() : "none";
  if (run_->pipeline()) {
    pipeline += ", " + std::to_string(online.size()) + " poses";
    if (!snapshot_.particles.empty()) {
      pipeline += ", " + std::to_string(snapshot_.particles.size()) + " particles";
    }
    if (!snapshot_.loop_closures.empty()) {
      pipeline += ", " + std::to_string(snapshot_.loop_closures.size()) + " loop closures";
    }
  }
  const std::string drive = run_->takenOver()                  ? "by hand"
                            : !config_.drive.empty()           ? "recorded commands"
                            : run_->routeFollower() != nullptr ? "route follower"
                                                               : "standing";
  text.status_left = "Time\nSpeed\nPosition error\nPipeline\nDrive\nHelp";
  text.status_right = number("%.2f s", run_->time()) + number(" of %g s", config_.duration) + "\n" +
                      speed + "\n" + error + "\n" + pipeline + "\n" + drive + "\nH";
  if (help_) {
    text.help_left = kHelpKeys;
    text.help_right = kHelpActions;
  }
  if (overlays_.map && snapshot_.map.width() > 0) {
    std::optional<core::Pose2> estimate;
    if (!online.empty()) estimate = online.back().pose;
    text.panel_rgb =
        mapPanelPixels(snapshot_.map, run_->liveScene().basePose2(), estimate, kMapPanelSize);
    text.panel_size = kMapPanelSize;
  }
  return text;
}

void ViewerSession::screenshot(const std::string& path) {
  int width = 0, height = 0;
  const std::vector<unsigned char> rgb = window_->readPixels(width, height);
  core::writeFileAtomically(path, core::encodePngRgb8(width, height, {rgb.begin(), rgb.end()}));
  std::fprintf(stderr, "screenshot %s at %.3f s\n", path.c_str(), run_->time());
}

}  // namespace slamsim::viewer
