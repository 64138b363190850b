#pragma once

#include <array>
#include <limits>
#include <vector>

#include "config/ConfigFields.h"
#include "sim/TwistSchedule.h"

namespace slamsim::harness {

// Bounds of a drive command: twice the robot's top speed, and a turn a robot cannot reach.
constexpr double kMaxDriveSpeed = 2.0;     // m/s
constexpr double kMaxDriveYawRate = 10.0;  // rad/s

// The `drive:` section: body twists held from their times, as a hand-driven session recorded
// them, and without a route the rate of the controller that hands them on.
struct DriveSection {
  std::vector<sim::TimedTwist> commands;
  double control_rate = 100.0;  // Hz
  // Set before reading, not keys. With a route, route.control_rate holds for both, so drive
  // has no control_rate of its own; the physics rate is the highest control_rate can be.
  bool after_route = false;
  double max_control_rate = std::numeric_limits<double>::infinity();

  template <class Fields>
  void fields(Fields& f) {
    f.rows(
        "commands", commands, "[t, vx, vy, wz]",
        [](const sim::TimedTwist& c) {
          return std::array<double, 4>{c.time, c.twist.vx, c.twist.vy, c.twist.wz};
        },
        [](const std::array<double, 4>& r) {
          return sim::TimedTwist{r[0], {r[1], r[2], r[3]}};
        });
    if (!after_route) f("control_rate", control_rate, config::Range{0.0, max_control_rate, true});
  }

  // Checks across keys: command times increasing and within the run's `duration`, speeds and
  // yaw rates within bounds, no control_rate beside a route. Throws config::ConfigError at the
  // offending command or key.
  void validate(const config::ConfigNode& drive, double duration) const;
};

}  // namespace slamsim::harness
