#pragma once

#include <cstdint>
#include <vector>

namespace slamsim::core {

// A 3D lidar scan in the sensor frame; each point carries its own time offset from `time`
// (the scan start), its ring (laser index, 0 for patterns without rings) and its range.
struct PointCloud {
  struct Point {
    float x = 0.0f;
    float y = 0.0f;
    float z = 0.0f;
    float time = 0.0f;  // s after the scan start
    std::uint16_t ring = 0;

    template <class Self, class Visit>
    static void fields(Self& s, Visit& visit) {
      visit(s.x);
      visit(s.y);
      visit(s.z);
      visit(s.time);
      visit(s.ring);
    }
  };
  double time = 0.0;
  // s from the scan start to its last firing, whether that returned or not (0: unknown, and
  // the last point's time stands in), so a scan that lost every return still has an end.
  double duration = 0.0;
  std::vector<Point> points;  // returns only; beams without a return are left out

  // Every member, in the order the SLAM input log stores them.
  template <class Self, class Visit>
  static void fields(Self& s, Visit& visit) {
    visit(s.time);
    visit(s.duration);
    visit(s.points);
  }
};

}  // namespace slamsim::core
