#include "viewer/SessionScenario.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace slamsim::viewer {

namespace {

// Thresholds are written with three decimals, rounded away from the measured value (a value
// already on a millimetre, give or take its binary rounding, stays).
double roundedUp(double v) { return std::ceil(v * 1000.0 - 1e-6) / 1000.0; }
double roundedDown(double v) { return std::floor(v * 1000.0 + 1e-6) / 1000.0; }

YAML::Node sessionExpectations(const harness::RunResult& result) {
  YAML::Node expect(YAML::NodeType::Map);
  if (result.trajectory_errors && result.trajectory_errors->poses > 0) {
    const double ate = result.trajectory_errors->ate_rmse;
    expect["ate_rmse_max"] = exactNumber(roundedUp(std::max(1.25 * ate, ate + 0.005)));
  }
  if (result.map_agreement) {
    expect["map_iou_min"] = exactNumber(roundedDown(0.9 * result.map_agreement->iou));
  }
  if (result.trajectory3d_errors) {
    const double ate = result.trajectory3d_errors->ate_rmse;
    expect["ate_3d_rmse_max"] = exactNumber(roundedUp(std::max(1.25 * ate, ate + 0.005)));
  }
  return expect;
}

}  // namespace

std::string exactNumber(double v) {
  char text[40];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    if (std::strtod(text, nullptr) == v) break;
  }
  return text;
}

std::string sessionScenarioYaml(const Session& session) {
  const harness::ScenarioConfig& config = *session.config;
  YAML::Node tree = session.scenario->tree();
  tree["name"] = config.name + "_session";
  tree["description"] = "driven by hand in slamsim view from " + config.source;
  tree["seed"] = std::to_string(config.seed);
  tree["duration"] = exactNumber(session.duration);
  tree.remove("drive");
  const bool from_first_tick = !session.commands.empty() && session.commands.front().time <= 0.0;
  if (from_first_tick && tree["route"]) tree.remove("route");
  if (!session.commands.empty()) {
    YAML::Node drive(YAML::NodeType::Map);
    YAML::Node rows(YAML::NodeType::Sequence);
    for (const sim::TimedTwist& c : session.commands) {
      YAML::Node row(YAML::NodeType::Sequence);
      row.SetStyle(YAML::EmitterStyle::Flow);
      row.push_back(exactNumber(c.time));
      row.push_back(exactNumber(c.twist.vx));
      row.push_back(exactNumber(c.twist.vy));
      row.push_back(exactNumber(c.twist.wz));
      rows.push_back(row);
    }
    drive["commands"] = rows;
    if (!tree["route"]) drive["control_rate"] = exactNumber(config.control_rate);
    tree["drive"] = drive;
  } else if (!tree["route"]) {
    // Commands that were never reached, and no route: the robot stood still throughout.
    YAML::Node drive(YAML::NodeType::Map);
    drive["commands"] = YAML::Load("[[0, 0, 0, 0]]");
    drive["control_rate"] = exactNumber(config.control_rate);
    tree["drive"] = drive;
  }
  tree["expect"] =
      session.result ? sessionExpectations(*session.result) : YAML::Node(YAML::NodeType::Map);
  YAML::Emitter out;
  out << tree;
  return "# A session driven in slamsim view, from " + config.source +
         ".\n# drive.commands: [t, vx, vy, wz], the body twist (m/s, rad/s) held from t (s).\n" +
         "# Replay it headless: slamsim run THIS_FILE --out DIR\n" + std::string(out.c_str()) +
         "\n";
}

}  // namespace slamsim::viewer
