#pragma once

#include <Eigen/Core>
#include <vector>

namespace slamsim::core {

// Which points of a scan (sensor frame, in beam order) sample a surface more sparsely than the
// beams can resolve it: a point lying on the straight line between its two neighbouring beams'
// points (within `tolerance`, and between them) while those lie up to `max_gap` away — a wall
// far off or seen at a grazing angle, whose one-degree beams land metres apart. Such a point is
// where a beam happened to land, not a feature: the next scan's beams land elsewhere on the
// same wall. A pole, a chair leg or a corner is not on the line through its neighbours (they
// hit what stands behind it, or the other wall), so it stays a feature.
struct SparseSurfaceSettings {
  double max_gap = 2.0;     // m, to each neighbour: farther apart they may be different surfaces
  double tolerance = 0.05;  // m, off the line through the neighbours (range noise and curvature)
};

std::vector<bool> sparseSurfaceSamples(const std::vector<Eigen::Vector2d>& points,
                                       const SparseSurfaceSettings& settings = {});

}  // namespace slamsim::core
