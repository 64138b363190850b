#pragma once

#include <cmath>
#include <numeric>
#include <vector>

#include "TestPaths.h"
#include "sim/Scene.h"

namespace slamsim::sensors::test {

// A scene of a test world with the robot at `start`, settled on its rollers, and `obstacles`.
inline sim::Scene makeScene(const std::string& world, const core::Pose2& start = {},
                            const std::vector<sim::MovingObstacle>& obstacles = {}) {
  const sim::RobotDescription robot = sim::RobotDescription::load(slamsim::test::robotYaml());
  return sim::Scene::create(slamsim::test::testWorldDir(world) + "/world.xml", robot, start, {},
                            obstacles);
}

inline double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

// Sample standard deviation (n - 1).
inline double stddev(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace slamsim::sensors::test
