#include "harness/run/ScanTruth.h"

#include <cmath>
#include <iterator>

#include "slam_core/geometry/TrajectoryInterpolation.h"

namespace slamsim::harness {

std::vector<core::PosePair> ScanTruth::pair(
    const std::vector<core::PoseEstimate>& estimates) const {
  std::vector<core::PosePair> pairs;
  for (const core::PoseEstimate& e : estimates) {
    auto hi = by_time_.lower_bound(e.time - 1e-9);
    if (hi == by_time_.end()) continue;
    if (std::abs(hi->first - e.time) <= 1e-9 || hi == by_time_.begin()) {
      if (std::abs(hi->first - e.time) <= 1e-9) pairs.push_back({e.time, e.pose, hi->second});
      continue;
    }
    const auto lo = std::prev(hi);
    const double f = (e.time - lo->first) / (hi->first - lo->first);
    pairs.push_back({e.time, e.pose, core::interpolate(lo->second, hi->second, f)});
  }
  return pairs;
}

}  // namespace slamsim::harness
