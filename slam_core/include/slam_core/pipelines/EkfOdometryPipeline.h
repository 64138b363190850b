#pragma once

#include <optional>

#include "slam_core/fusion/EkfOdometry.h"
#include "slam_core/mapping/OccupancyGrid.h"
#include "slam_core/pipelines/SlamPipeline.h"

namespace slamsim::core {

// ekf_le's keys: the odometry model.
struct EkfLeSettings {
  OdometryModelSettings odometry;
  template <class Fields>
  void fields(Fields& f) {
    odometry.fields(f);
  }
};

// ekf_lei's keys: the filter's model of the IMU, and the odometry model.
struct EkfLeiSettings {
  InertialNoise imu_noise;
  OdometryModelSettings odometry;
  template <class Fields>
  void fields(Fields& f) {
    f.section("imu_noise", imu_noise);
    odometry.fields(f);
  }
};

// `ekf_le` and `ekf_lei` (EkfOdometry): each wheel-odometry reading predicts (ekf_le) or
// measures the displacement (ekf_lei, where the IMU predicts), and each scan is matched and
// fused at its last beam. Poses are final when made.
class EkfOdometryPipeline : public SlamPipeline {
 public:
  EkfOdometryPipeline(const EkfOdometrySettings& settings, const Pose2& origin);

  void setDrive(DriveKind drive) override { ekf_.setDrive(drive); }
  std::vector<PoseEstimate> trajectory() const override { return trajectory_; }
  OccupancyRaster map() const override { return grid_.toRaster(); }
  std::vector<PipelineCounter> counters() const override;

 protected:
  OnlineEstimate consume(const OdometryReading& reading) override;
  OnlineEstimate consume(const ImuSample& sample) override {
    ekf_.addImu(sample);
    return {};
  }
  OnlineEstimate consume(const ScanMessage& message) override;

 private:
  EkfOdometry ekf_;
  std::optional<OdometryReading> last_odometry_;
  OccupancyGrid grid_;
  std::vector<PoseEstimate> trajectory_;
};

}  // namespace slamsim::core
