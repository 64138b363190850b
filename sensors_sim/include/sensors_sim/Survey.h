#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace slamsim::sensors {

// worlds/<name>/survey.yaml: surveyed control points (markers) and total-station setups.
struct Survey {
  struct ControlPoint {
    std::string name;
    Eigen::Vector3d position;
  };
  struct Station {
    std::string name;
    Eigen::Vector3d position;   // instrument centre (trunnion axis), world frame
    double zero_azimuth = 0.0;  // world heading (counter-clockwise from +x) of Hz = 0
  };
  std::vector<ControlPoint> control_points;
  std::vector<Station> stations;

  // Reads and validates the file; throws config::ConfigError naming file, line and key.
  static Survey load(const std::string& path);
  const Station* station(const std::string& name) const;
};

}  // namespace slamsim::sensors
