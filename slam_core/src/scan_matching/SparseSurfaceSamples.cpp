#include "slam_core/scan_matching/SparseSurfaceSamples.h"

#include <cmath>

namespace slamsim::core {

std::vector<bool> sparseSurfaceSamples(const std::vector<Eigen::Vector2d>& points,
                                       const SparseSurfaceSettings& settings) {
  std::vector<bool> sparse(points.size(), false);
  for (size_t i = 1; i + 1 < points.size(); ++i) {
    const Eigen::Vector2d& before = points[i - 1];
    const Eigen::Vector2d& p = points[i];
    const Eigen::Vector2d& after = points[i + 1];
    if ((p - before).norm() > settings.max_gap || (after - p).norm() > settings.max_gap) continue;
    const Eigen::Vector2d chord = after - before;
    const double length2 = chord.squaredNorm();
    if (length2 < 1e-18) continue;
    const Eigen::Vector2d offset = p - before;
    const double along = offset.dot(chord) / length2;
    if (along <= 0.0 || along >= 1.0) continue;
    const double across =
        std::abs(chord.x() * offset.y() - chord.y() * offset.x()) / std::sqrt(length2);
    sparse[i] = across <= settings.tolerance;
  }
  return sparse;
}

}  // namespace slamsim::core
