#include "slam_core/pipelines/SlamPipeline.h"

#include <stdexcept>

#include "slam_core/geometry/TrajectoryInterpolation.h"

namespace slamsim::core {

PoseEstimate SlamPipeline::addScan(const LidarScan&, const Pose2&) {
  throw std::logic_error("this pipeline takes no 2D scans");
}

StampedPose3 SlamPipeline::addCloud(const PointCloud&, const Eigen::Isometry3d&) {
  throw std::logic_error("this pipeline takes no 3D scans");
}

std::vector<StampedPose3> SlamPipeline::trajectory3d() const {
  std::vector<StampedPose3> out;
  for (const PoseEstimate& p : trajectory()) out.push_back(toPose3(p.pose, p.time));
  return out;
}

}  // namespace slamsim::core
