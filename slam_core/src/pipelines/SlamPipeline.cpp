#include "slam_core/pipelines/SlamPipeline.h"

#include <stdexcept>

#include "slam_core/geometry/TrajectoryInterpolation.h"

namespace slamsim::core {
namespace {

// Calls the pipeline's method of each alternative.
struct Dispatch {
  SlamPipeline& pipeline;
  OnlineEstimate operator()(const OdometryReading& m) const {
    pipeline.addOdometry(m);
    return {};
  }
  OnlineEstimate operator()(const ImuSample& m) const {
    pipeline.addImu(m);
    return {};
  }
  OnlineEstimate operator()(const ScanMessage& m) const {
    return pipeline.addScan(m.scan, m.laser_in_base);
  }
  OnlineEstimate operator()(const CloudMessage& m) const {
    return pipeline.addCloud(m.cloud, m.sensor_in_base);
  }
  OnlineEstimate operator()(const TotalStationMessage& m) const {
    pipeline.addTotalStation(m);
    return {};
  }
  OnlineEstimate operator()(const RgbdFrame& m) const {
    pipeline.addRgbd(m);
    return {};
  }
};

}  // namespace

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

OnlineEstimate dispatch(SlamPipeline& pipeline, const SlamMessage& message) {
  return std::visit(Dispatch{pipeline}, message);
}

}  // namespace slamsim::core
