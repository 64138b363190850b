#pragma once

#include <limits>
#include <vector>

namespace slamsim::core {

// One rotation of a planar lidar. Beam i points at angle_min + i * angle_increment in the
// sensor frame (counter-clockwise, x forward) and was measured at time + beam_time[i].
// A beam without a return holds +infinity (REP-117); ranges below range_min are not returned.
struct LidarScan {
  double time = 0.0;  // s, time of beam 0
  double angle_min = 0.0;
  double angle_increment = 0.0;
  double range_min = 0.0;
  double range_max = 0.0;
  std::vector<double> ranges;
  std::vector<double> beam_time;  // s, offset of each beam from `time`

  static constexpr double kNoReturn = std::numeric_limits<double>::infinity();
};

}  // namespace slamsim::core
