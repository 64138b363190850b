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

  // Every member, in the order the SLAM input log stores them.
  template <class Self, class Visit>
  static void fields(Self& s, Visit& visit) {
    visit(s.time);
    visit(s.angle_min);
    visit(s.angle_increment);
    visit(s.range_min);
    visit(s.range_max);
    visit(s.ranges);
    visit(s.beam_time);
  }
};

}  // namespace slamsim::core
