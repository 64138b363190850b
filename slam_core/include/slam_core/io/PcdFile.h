#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "slam_core/messages/PointCloud.h"

namespace slamsim::core {

// Binary PCD v0.7 (PCL, CloudCompare, Open3D) with fields x y z (float32), time (float32,
// s after the scan start) and ring (uint16).
std::string encodePcd(const PointCloud& cloud);
PointCloud decodePcd(const std::string& bytes);  // reads what encodePcd writes; throws IoError

// Binary PCD v0.7 with fields x y z only: a 3D map (map.pcd).
std::string encodePcdPoints(const std::vector<Eigen::Vector3f>& points);

}  // namespace slamsim::core
