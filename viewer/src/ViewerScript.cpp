#include "viewer/ViewerScript.h"

#include <GLFW/glfw3.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace slamsim::viewer {

namespace {

const std::map<std::string, int>& namedKeys() {
  static const std::map<std::string, int> keys = [] {
    std::map<std::string, int> k = {{"SPACE", GLFW_KEY_SPACE},
                                    {"ESCAPE", GLFW_KEY_ESCAPE},
                                    {"ENTER", GLFW_KEY_ENTER},
                                    {"BACKSPACE", GLFW_KEY_BACKSPACE},
                                    {"TAB", GLFW_KEY_TAB},
                                    {"UP", GLFW_KEY_UP},
                                    {"DOWN", GLFW_KEY_DOWN},
                                    {"LEFT", GLFW_KEY_LEFT},
                                    {"RIGHT", GLFW_KEY_RIGHT},
                                    {"PLUS", GLFW_KEY_EQUAL},
                                    {"MINUS", GLFW_KEY_MINUS},
                                    {"PERIOD", GLFW_KEY_PERIOD},
                                    {"LEFT_SHIFT", GLFW_KEY_LEFT_SHIFT}};
    for (char c = 'A'; c <= 'Z'; ++c) k[std::string(1, c)] = GLFW_KEY_A + (c - 'A');
    for (char c = '0'; c <= '9'; ++c) k[std::string(1, c)] = GLFW_KEY_0 + (c - '0');
    for (int f = 1; f <= 12; ++f) k["F" + std::to_string(f)] = GLFW_KEY_F1 + (f - 1);
    return k;
  }();
  return keys;
}

// Half a microsecond: far below a physics step, far above a time's text rounding.
constexpr double kTimeTolerance = 5e-7;

}  // namespace

int ViewerScript::keyCode(const std::string& name) {
  std::string upper;
  for (char c : name) upper += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  const auto it = namedKeys().find(upper);
  return it == namedKeys().end() ? -1 : it->second;
}

std::string ViewerScript::keyNames() {
  std::string names = "A-Z, 0-9, F1-F12";
  for (const auto& [name, code] : namedKeys()) {
    const bool function_key =
        name.size() > 1 && name[0] == 'F' && std::isdigit(static_cast<unsigned char>(name[1]));
    if (name.size() > 1 && !function_key) names += ", " + name;
  }
  return names;
}

ViewerScript ViewerScript::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot read the script");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

ViewerScript ViewerScript::parse(const std::string& text, const std::string& name) {
  ViewerScript script;
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    const std::string where = name + ":" + std::to_string(number) + ": ";
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string time_text, action, argument, extra;
    if (!(words >> time_text)) continue;  // blank or comment only
    ScriptEvent event;
    event.line = number;
    try {
      size_t used = 0;
      event.time = std::stod(time_text, &used);
      if (used != time_text.size()) throw std::invalid_argument("trailing text");
    } catch (const std::exception&) {
      throw std::invalid_argument(where + "'" + time_text + "' is not a time in seconds");
    }
    if (!std::isfinite(event.time) || event.time < 0.0) {
      throw std::invalid_argument(where + "the time must be a finite number >= 0");
    }
    if (!script.events_.empty() && event.time < script.events_.back().time) {
      std::ostringstream previous;
      previous << script.events_.back().time;
      throw std::invalid_argument(where + "events must not go back in time (" + time_text +
                                  " s after " + previous.str() + " s)");
    }
    if (!(words >> action)) throw std::invalid_argument(where + "an action must follow the time");
    words >> argument;
    if (words >> extra) throw std::invalid_argument(where + "unexpected '" + extra + "'");
    if (action == "press" || action == "release" || action == "tap") {
      event.kind = action == "press"     ? ScriptEvent::Kind::kPress
                   : action == "release" ? ScriptEvent::Kind::kRelease
                                         : ScriptEvent::Kind::kTap;
      if (argument.empty()) throw std::invalid_argument(where + action + " needs a key name");
      event.key = keyCode(argument);
      if (event.key < 0) {
        throw std::invalid_argument(where + "unknown key '" + argument + "' (known: " + keyNames() +
                                    ")");
      }
    } else if (action == "screenshot") {
      if (argument.empty()) throw std::invalid_argument(where + "screenshot needs a file name");
      event.kind = ScriptEvent::Kind::kScreenshot;
      event.file = argument;
    } else if (action == "quit") {
      if (!argument.empty()) throw std::invalid_argument(where + "quit takes no argument");
      event.kind = ScriptEvent::Kind::kQuit;
    } else {
      throw std::invalid_argument(where + "unknown action '" + action +
                                  "' (press, release, tap, screenshot, quit)");
    }
    script.events_.push_back(event);
  }
  return script;
}

std::vector<ScriptEvent> ScriptCursor::due(double time) {
  std::vector<ScriptEvent> out;
  if (!script_) return out;
  const std::vector<ScriptEvent>& events = script_->events();
  while (next_ < events.size() && events[next_].time <= time + kTimeTolerance) {
    out.push_back(events[next_++]);
  }
  return out;
}

double ScriptCursor::nextTime() const {
  if (!script_ || next_ >= script_->events().size()) return -1.0;
  return script_->events()[next_].time;
}

}  // namespace slamsim::viewer
