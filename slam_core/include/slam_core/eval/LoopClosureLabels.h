#pragma once

#include <vector>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/pipelines/SlamPipeline.h"

namespace slamsim::core {

// How far an accepted closure's relative pose may be from the true relative pose and still
// count as a true closure. A correct match is accurate to a few centimetres; a false one (a
// similar-looking place) is off by the distance between the places, usually metres.
struct LoopClosureTolerance {
  double translation = 0.15;  // m
  double rotation = 0.0524;   // rad (3 degrees)
};

struct LoopClosureLabels {
  size_t accepted = 0;
  size_t true_closures = 0;
  size_t false_closures = 0;
  double precision = 1.0;     // true / accepted (1 when none was accepted: nothing was wrong)
  std::vector<bool> is_true;  // per closure, in the given order
};

// Labels each closure true or false by comparing its relative pose with truth[from].between(
// truth[to]), where truth[i] is the true base pose at scan i.
LoopClosureLabels labelLoopClosures(const std::vector<LoopClosure>& closures,
                                    const std::vector<Pose2>& truth,
                                    const LoopClosureTolerance& tolerance = {});

}  // namespace slamsim::core
