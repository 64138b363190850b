#pragma once

#include <string>
#include <vector>

namespace slamsim::app {

struct ViewArgs {
  std::string scenario;
  std::vector<std::string> overrides;
  long long seed = -1;
  std::string script;        // timed key events (viewer/ViewerScript.h)
  std::string save_session;  // the session as a scenario file
  std::string out;           // the session's run outputs, as `slamsim run` writes them
  bool force = false;
  std::string speed = "1";  // simulated seconds per wall second, or "max"
  int width = 1280;
  int height = 720;
  bool paused = false;
  bool free_camera = false;
  std::string screenshot_dir = ".";
};

// `slamsim view`: the scenario in a window; returns the exit code.
int viewCommand(const ViewArgs& args);

}  // namespace slamsim::app
