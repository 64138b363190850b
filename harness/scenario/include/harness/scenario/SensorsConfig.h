#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "sensors_sim/ImuSensor.h"
#include "sensors_sim/Lidar2dSensor.h"
#include "sensors_sim/Lidar3dSensor.h"
#include "sensors_sim/RayCaster.h"
#include "sensors_sim/RgbdCamera.h"
#include "sensors_sim/TotalStationSensor.h"
#include "sensors_sim/WheelEncoderSensor.h"

namespace slamsim::harness {

// The enabled sensors of `sensors:`. Each member belongs to one SensorRegistry entry, which
// reads it and echoes it (harness/SensorRegistry.h).
struct SensorsConfig {
  std::optional<sensors::Lidar2dConfig> lidar2d;
  std::optional<sensors::Lidar3dConfig> lidar3d;
  std::optional<sensors::RgbdConfig> rgbd;
  std::optional<sensors::ImuConfig> imu;
  std::optional<sensors::WheelEncoderConfig> encoders;
  std::optional<sensors::TotalStationConfig> total_station;
  std::string survey_yaml;  // the world's survey.yaml, when a total station is enabled
  // `sensors.raycaster`: how the lidars and the total station cast rays (same distances).
  sensors::RayCasterBackend raycaster = sensors::RayCasterBackend::kEmbree;

  // Every enabled sensor's echo, in registry order.
  nlohmann::ordered_json toJson() const;
};

}  // namespace slamsim::harness
