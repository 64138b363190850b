#pragma once

#include <optional>

#include "slam_core/odometry/OdometryBuffer.h"
#include "slam_core/pipelines/SlamPipeline.h"

namespace slamsim::core {

// A pipeline that keeps the wheel odometry it is given and looks it up at each scan's stamp:
// odometry arrives at the encoders' rate, scans at the lidar's, and the two clocks differ.
class OdometryBufferingPipeline : public SlamPipeline {
 protected:
  OnlineEstimate consume(const OdometryReading& reading) override {
    odometry_.add(reading);
    return {};
  }
  // The newest reading taken at or before `time`; nothing before the first.
  std::optional<OdometryReading> odometryAtOrBefore(double time) const {
    return odometry_.atOrBefore(time);
  }

 private:
  OdometryBuffer odometry_;
};

}  // namespace slamsim::core
