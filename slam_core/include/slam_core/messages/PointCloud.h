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
  };
  double time = 0.0;
  // s from the scan start to its last firing, whether that returned or not (0: unknown, and
  // the last point's time stands in), so a scan that lost every return still has an end.
  double duration = 0.0;
  std::vector<Point> points;  // returns only; beams without a return are left out
};

}  // namespace slamsim::core
