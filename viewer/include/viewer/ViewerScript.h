#pragma once

#include <string>
#include <vector>

namespace slamsim::viewer {

// One scripted input of a viewer session, due at a simulated time.
struct ScriptEvent {
  enum class Kind { kPress, kRelease, kTap, kScreenshot, kQuit };
  double time = 0.0;  // s of simulated time
  Kind kind = Kind::kTap;
  int key = 0;       // GLFW key code (press, release, tap)
  std::string file;  // screenshot path
  int line = 0;      // in the script file, for messages
};

// A `--script` file: timed key events that stand in for a person at the keyboard, so a
// session can run unattended (under Xvfb in tests) and the same way every time. One event per
// line, "TIME ACTION [ARG]", '#' starts a comment:
//   1.0 press W            hold a key from 1 s of simulated time ...
//   3.0 release W          ... until 3 s
//   3.0 tap 1              press and release (toggles, camera, pause)
//   4.0 screenshot a.png   save the window as PNG
//   4.0 quit               end the session
// Times are simulated seconds, not decreasing. The viewer stops its frames at each event's
// time, so the event takes effect at the same physics step whatever the frame rate.
class ViewerScript {
 public:
  // Throws std::invalid_argument "FILE:LINE: problem" for a malformed line or an unknown key.
  static ViewerScript load(const std::string& path);
  static ViewerScript parse(const std::string& text, const std::string& name);

  const std::vector<ScriptEvent>& events() const { return events_; }

  // The GLFW code of a key name (W, 1, SPACE, UP, F1, ESCAPE, PLUS, ...); -1 when unknown.
  static int keyCode(const std::string& name);
  // Every key name keyCode() knows, for messages.
  static std::string keyNames();

 private:
  std::vector<ScriptEvent> events_;
};

// Where a script stands in a session: which events are due, and when the next one is.
class ScriptCursor {
 public:
  explicit ScriptCursor(const ViewerScript* script) : script_(script) {}

  // Events due at `time` (with the rounding of a step time), each once, in file order.
  std::vector<ScriptEvent> due(double time);
  // Time of the next event not yet taken, or a negative value when none is left.
  double nextTime() const;
  bool active() const { return script_ != nullptr; }

 private:
  const ViewerScript* script_;
  size_t next_ = 0;
};

}  // namespace slamsim::viewer
