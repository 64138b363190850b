#include "slam_core/eval/LoopClosureLabels.h"

#include <cmath>
#include <stdexcept>

namespace slamsim::core {

LoopClosureLabels labelLoopClosures(const std::vector<LoopClosure>& closures,
                                    const std::vector<Pose2>& truth,
                                    const LoopClosureTolerance& tolerance) {
  LoopClosureLabels labels;
  for (const LoopClosure& c : closures) {
    if (c.from_scan >= truth.size() || c.to_scan >= truth.size()) {
      throw std::out_of_range("labelLoopClosures: closure names a scan without ground truth");
    }
    const Pose2 error = truth[c.from_scan].between(truth[c.to_scan]).between(c.relative);
    const bool ok = std::hypot(error.x, error.y) <= tolerance.translation &&
                    std::abs(normalizeAngle(error.yaw)) <= tolerance.rotation;
    labels.is_true.push_back(ok);
    ++labels.accepted;
    ++(ok ? labels.true_closures : labels.false_closures);
  }
  if (labels.accepted > 0) {
    labels.precision = static_cast<double>(labels.true_closures) / labels.accepted;
  }
  return labels;
}

}  // namespace slamsim::core
