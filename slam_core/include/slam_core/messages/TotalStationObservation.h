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

  // Every member, in the order the SLAM input log stores them.
  template <class Self, class Visit>
  static void fields(Self& s, Visit& visit) {
    visit(s.time);
    visit(s.station);
    visit(s.target);
    visit(s.horizontal_angle);
    visit(s.vertical_angle);
    visit(s.slope_distance);
    visit(s.position);
  }
};

}  // namespace slamsim::core
