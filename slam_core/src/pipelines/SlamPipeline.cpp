#include "slam_core/pipelines/SlamPipeline.h"

#include <stdexcept>

#include "slam_core/geometry/TrajectoryInterpolation.h"

namespace slamsim::core {

OnlineEstimate SlamPipeline::add(const SlamMessage& message) {
  return std::visit([this](const auto& m) { return consume(m); }, message);
}

PoseEstimate SlamPipeline::addScan(const LidarScan& scan, const Pose2& laser_in_base) {
  const OnlineEstimate online = add(ScanMessage{scan, laser_in_base});
  if (const auto* estimate = std::get_if<PoseEstimate>(&online)) return *estimate;
  throw std::logic_error("this pipeline takes no 2D scans");
}

StampedPose3 SlamPipeline::addCloud(const PointCloud& cloud,
                                    const Eigen::Isometry3d& sensor_in_base) {
  const OnlineEstimate online = add(CloudMessage{cloud, sensor_in_base});
  if (const auto* estimate = std::get_if<StampedPose3>(&online)) return *estimate;
  throw std::logic_error("this pipeline takes no 3D scans");
}

std::vector<StampedPose3> SlamPipeline::trajectory3d() const {
  std::vector<StampedPose3> out;
  for (const PoseEstimate& p : trajectory()) out.push_back(toPose3(p.pose, p.time));
  return out;
}

}  // namespace slamsim::core
