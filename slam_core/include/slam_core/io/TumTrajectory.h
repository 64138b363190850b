#pragma once

#include <string>
#include <vector>

#include "slam_core/geometry/StampedPose3.h"

namespace slamsim::core {

// TUM RGB-D trajectory format, one pose a line: `t x y z qx qy qz qw` (evo, rpg tools).
std::string formatTum(const std::vector<StampedPose3>& poses);
void writeTum(const std::string& path, const std::vector<StampedPose3>& poses);
// Parses a TUM file; '#' lines are comments. Throws IoError naming path and line on bad input.
std::vector<StampedPose3> readTum(const std::string& path);

}  // namespace slamsim::core
