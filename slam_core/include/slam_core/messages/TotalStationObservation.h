#pragma once

#include <Eigen/Core>
#include <string>

namespace slamsim::core {

// A polar measurement of a target by a total station, and the point it implies in the world
// frame. Horizontal angle: clockwise from the station's zero direction, in [0, 2 pi). Vertical
// angle: zenith angle (0 straight up, pi/2 level). Slope distance: along the line of sight.
struct TotalStationObservation {
  double time = 0.0;  // s, when the target was where it was measured
  std::string station;
  std::string target;  // "prism" for the robot, or a control point's name
  double horizontal_angle = 0.0;
  double vertical_angle = 0.0;
  double slope_distance = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world frame, from the noisy polar values
};

}  // namespace slamsim::core
