#pragma once

#include <string>

#include "slam_core/messages/PointCloud.h"

namespace slamsim::core {

// Binary PCD v0.7 (PCL, CloudCompare, Open3D) with fields x y z (float32), time (float32,
// s after the scan start) and ring (uint16).
std::string encodePcd(const PointCloud& cloud);
PointCloud decodePcd(const std::string& bytes);  // reads what encodePcd writes; throws IoError

}  // namespace slamsim::core
