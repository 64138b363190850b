#pragma once

#include <Eigen/Core>
#include <vector>

#include "slam_core/lidar3d/TimedPoint.h"

namespace slamsim::core {

// The total-station research's point-cloud preprocessing: PCL's voxel grid, and PCL's
// statistical outlier removal rule.

std::vector<Eigen::Vector3d> positionsOf(const std::vector<TimedPoint>& points);

// One point per occupied cubic voxel of side `leaf`: the centroid of its points
// (pcl::VoxelGrid). Output in voxel order, so the same input gives the same output.
std::vector<Eigen::Vector3d> voxelDownsample(const std::vector<Eigen::Vector3d>& points,
                                             double leaf);
std::vector<TimedPoint> voxelDownsample(const std::vector<TimedPoint>& points, double leaf);

// Drops points whose mean distance to their `neighbours` nearest neighbours exceeds the
// cloud's mean of that distance by more than `std_ratio` standard deviations
// (pcl::StatisticalOutlierRemoval's rule, searched with nanoflann): isolated returns from
// dust, glass or mixed pixels.
// `neighbours` 0 returns the input.
std::vector<Eigen::Vector3d> removeStatisticalOutliers(const std::vector<Eigen::Vector3d>& points,
                                                       int neighbours, double std_ratio);
std::vector<TimedPoint> removeStatisticalOutliers(const std::vector<TimedPoint>& points,
                                                  int neighbours, double std_ratio);

}  // namespace slamsim::core
