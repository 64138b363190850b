#include "sim/MovingObstacle.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "sim/ObstaclePath.h"

namespace slamsim::sim {
namespace {

// Shortest text that reads back as exactly `v`, so the body starts where ObstaclePath says.
std::string number(double v) {
  char text[32];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(text, sizeof(text), "%.*g", digits, v);
    if (std::strtod(text, nullptr) == v) break;
  }
  return text;
}

std::string geom(const std::string& name, const std::string& shape, const char* rgba) {
  return "      <geom name=\"" + name + "\" " + shape + " rgba=\"" + rgba +
         "\" contype=\"0\" conaffinity=\"0\" group=\"" + std::to_string(kObstacleGeomGroup) +
         "\"/>\n";
}

// A walking person in the body frame (x forward, z up from the floor): two legs, whose 15 cm
// sections a 2D lidar at knee height sees as a leg detector expects, a torso 0.5 m across the
// shoulders and a head reaching 1.7 m.
std::string personGeoms(const std::string& body) {
  return geom(body + "_leg_left",
              "type=\"capsule\" size=\"0.075\" fromto=\"0 0.11 0.075 0 0.11 0.85\"",
              "0.2 0.25 0.4 1") +
         geom(body + "_leg_right",
              "type=\"capsule\" size=\"0.075\" fromto=\"0 -0.11 0.075 0 -0.11 0.85\"",
              "0.2 0.25 0.4 1") +
         geom(body + "_torso", "type=\"ellipsoid\" size=\"0.13 0.25 0.33\" pos=\"0 0 1.2\"",
              "0.75 0.2 0.2 1") +
         geom(body + "_head", "type=\"sphere\" size=\"0.1\" pos=\"0 0 1.6\"", "0.9 0.75 0.6 1");
}

std::string cartGeoms(const std::string& body, const std::array<double, 3>& size) {
  const std::string half =
      number(size[0] / 2.0) + " " + number(size[1] / 2.0) + " " + number(size[2] / 2.0);
  return geom(body + "_box",
              "type=\"box\" size=\"" + half + "\" pos=\"0 0 " + number(size[2] / 2.0) + "\"",
              "0.55 0.6 0.65 1");
}

}  // namespace

std::string pathProblem(const MovingObstacle& obstacle) {
  const auto& w = obstacle.waypoints;
  if (w.size() < 2) return "a path needs at least two waypoints";
  for (size_t i = 1; i < w.size(); ++i) {
    if (w[i] == w[i - 1]) {
      return "waypoints " + std::to_string(i - 1) + " and " + std::to_string(i) +
             " are the same point";
    }
  }
  if (obstacle.mode == PathMode::kLoop && w.front() == w.back()) {
    return "a loop returns to its first waypoint by itself; leave out the last";
  }
  return "";
}

bool validObstacleName(const std::string& name) {
  if (name.empty()) return false;
  for (const char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') return false;
  }
  return true;
}

std::string obstacleBodyName(const MovingObstacle& obstacle) { return "obstacle_" + obstacle.name; }

std::string movingObstaclesXml(const std::vector<MovingObstacle>& obstacles) {
  if (obstacles.empty()) return "";
  std::string xml = "  <worldbody>\n";
  for (const MovingObstacle& o : obstacles) {
    const core::Pose2 start = ObstaclePath(o).poseAt(0.0);
    const std::string body = obstacleBodyName(o);
    xml += "    <body name=\"" + body + "\" mocap=\"true\" pos=\"" + number(start.x) + " " +
           number(start.y) + " " + number(o.z) + "\" quat=\"" + number(std::cos(start.yaw / 2.0)) +
           " 0 0 " + number(std::sin(start.yaw / 2.0)) + "\">\n";
    xml += o.kind == ObstacleKind::kPerson ? personGeoms(body) : cartGeoms(body, o.size);
    xml += "    </body>\n";
  }
  return xml + "  </worldbody>\n";
}

}  // namespace slamsim::sim
