#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/geometry/StampedPose3.h"
#include "slam_core/messages/SlamMessage.h"

namespace slamsim::harness {

// The ground truth a message is scored against, carried beside it (never to the pipeline) so
// that it arrives with the message, late or not at all as the transport faults decide.
struct MessageTruth {
  // 2D scans: the base at the scan's first beam; 3D scans: the base of the step that completed
  // the scan, in the plane.
  std::optional<core::Pose2> base2d;
  // 3D scans: the base of the step that completed the scan.
  std::optional<core::StampedPose3> base3d;
};

// Which truths a message of `kind` carries: what the SLAM feed scores each kind against, and so
// what the SLAM input log stores beside it.
struct TruthShape {
  bool base3d = false;
  bool base2d = false;
};
inline TruthShape truthShapeOf(core::MessageKind kind) {
  if (kind == core::MessageKind::kLidar2d) return {false, true};
  if (kind == core::MessageKind::kLidar3d) return {true, true};
  return {};
}

// What the SLAM side of a run receives, in the order it receives it: each message as the
// pipeline is handed it (after transport faults) with its truth, and the ground truth of each
// 2D scan's beams. A run feeds it from the simulation; a recording of it (SlamInputLog) feeds a
// replay the same calls in the same order.
class SlamInputSink {
 public:
  virtual ~SlamInputSink() = default;

  // The robot's base pose at the start, in the world (3D pipelines start their map there).
  virtual void start3d(const Eigen::Isometry3d& base_at_start) = 0;
  // A 2D scan was completed: the true base poses at its first and its last beam.
  virtual void scanTruth(double start, const core::Pose2& at_start, double end,
                         const core::Pose2& at_end) = 0;
  // A message reaches the SLAM side.
  virtual void message(const core::SlamMessage& message, const MessageTruth& truth) = 0;
};

}  // namespace slamsim::harness
