#pragma once

#include <map>
#include <vector>

#include "slam_core/eval/TrajectoryMetrics.h"
#include "slam_core/geometry/Pose2.h"
#include "slam_core/pipelines/SlamPipeline.h"

namespace slamsim::harness {

// The true base pose at the instants SLAM estimates refer to: the first and the last beam of
// each scan. Estimates are scored at exactly these instants, interpolated between them only
// for a pipeline that stamps its poses elsewhere.
class ScanTruth {
 public:
  void add(double time, const core::Pose2& truth) { by_time_.emplace(time, truth); }
  void addScanStart(const core::Pose2& truth) { at_scan_start_.push_back(truth); }
  const std::vector<core::Pose2>& atScanStart() const { return at_scan_start_; }

  // Each estimate with the truth of its instant; estimates outside the known times are left out.
  std::vector<core::PosePair> pair(const std::vector<core::PoseEstimate>& estimates) const;

 private:
  std::map<double, core::Pose2> by_time_;
  std::vector<core::Pose2> at_scan_start_;
};

}  // namespace slamsim::harness
