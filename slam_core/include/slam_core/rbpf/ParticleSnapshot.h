#pragma once

#include <string>
#include <vector>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/mapping/OccupancyRaster.h"

namespace slamsim::core {

// particles_*.png: the particle cloud over a map, like the before/after figures of RBPF
// papers. The whole map (occupied black, free white, unknown grey) with every particle as a
// red dot and heading tick and the best one in blue; in the top-left corner a 2 m x 2 m inset
// around the cloud's mean at 1 px per 5 mm, where a cloud of a few centimetres is visible.
// A title line gives `caption`. Deterministic: the same inputs give the same bytes.
std::string encodeParticleSnapshotPng(const OccupancyRaster& map,
                                      const std::vector<Pose2>& particles, size_t best,
                                      const std::string& caption);

}  // namespace slamsim::core
