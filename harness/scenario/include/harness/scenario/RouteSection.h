#pragma once

#include <array>
#include <cmath>
#include <limits>

#include "config/ConfigFields.h"
#include "sim/RouteFollower.h"

namespace slamsim::harness {

// The `route:` section: the route the robot follows and the rate of the controller that
// follows it. Its keys are those of sim::RouteSpec with control_rate among them, which the
// scenario keeps apart from the route since drive commands run at that rate too.
struct RouteSection {
  sim::RouteSpec spec;
  double control_rate = 100.0;  // Hz
  // The physics rate, the highest control_rate can be; set before reading, not a key.
  double max_control_rate = std::numeric_limits<double>::infinity();

  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    f.rows(
        "waypoints", spec.waypoints, "[x, y]",
        [](const Eigen::Vector2d& w) {
          return std::array<double, 2>{w.x(), w.y()};
        },
        [](const std::array<double, 2>& r) { return Eigen::Vector2d(r[0], r[1]); });
    f("closed", spec.closed);
    f("laps", spec.laps, Range::closed(1, 1000));
    f("speed", spec.speed, Range{0.0, 2.0, true, false});
    f("acceleration", spec.acceleration, Range{0.0, 10.0, true, false});
    f("yaw_rate", spec.yaw_rate, Range{0.0, 10.0, true, false});
    f("lookahead", spec.lookahead, Range{0.0, 5.0, true, false});
    f("goal_tolerance", spec.goal_tolerance, Range{0.0, 1.0, true, false});
    f.choice("heading", spec.heading,
             {{"along_path", sim::HeadingMode::kAlongPath}, {"fixed", sim::HeadingMode::kFixed}});
    f("control_rate", control_rate, Range{0.0, max_control_rate, true});
    // fixed_yaw and checkpoints come last and only when set, so routes without them echo (and
    // hash) as they did before the keys existed.
    f.optional("fixed_yaw", spec.fixed_yaw, Range::closed(-M_PI, M_PI));
    f.sections("checkpoints", spec.checkpoints);
  }

  // Checks across keys: more than one lap only on a closed route, fixed_yaw only with a fixed
  // heading, checkpoints at waypoints the route has. Throws config::ConfigError at the key.
  void validate(const config::ConfigNode& route) const;
};

}  // namespace slamsim::harness
