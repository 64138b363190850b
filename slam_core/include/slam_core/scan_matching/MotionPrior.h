#pragma once

#include <cstddef>
#include <deque>
#include <optional>

#include "config/ConfigNode.h"
#include "slam_core/geometry/Pose2.h"

namespace slamsim::core {

struct MotionPriorSettings {
  // How far an odometry step may depart from the constant-velocity prediction: the robot's
  // largest accelerations (the prediction's error grows with half of them times dt^2), plus a
  // tolerance for odometry noise and the velocity estimate's own error. Spikes of 20 degrees
  // in one reading lie far outside; a fast turn's angular acceleration does not.
  double max_acceleration = 3.0;           // m/s^2
  double max_angular_acceleration = 12.0;  // rad/s^2
  double tolerance_translation = 0.1;      // m
  double tolerance_rotation = 0.1;         // rad
  // The velocity is estimated over at least this span of committed poses (stamps of real logs
  // can lie a millisecond apart), and trusted for gaps up to max_gap: after a longer gap the
  // robot may have done anything, and the odometry is taken as it is.
  double velocity_window = 0.2;  // s
  double max_gap = 1.0;          // s

  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    f("max_acceleration", max_acceleration, Range::positive());
    f("max_angular_acceleration", max_angular_acceleration, Range::positive());
    f("tolerance_translation", tolerance_translation, Range::nonNegative());
    f("tolerance_rotation", tolerance_rotation, Range::nonNegative());
    f("velocity_window", velocity_window, Range::positive());
    f("max_gap", max_gap, Range::positive());
  }
};

// Where the prior pose of a scan came from.
enum class PriorSource {
  kOdometry,          // the odometry step, checked against the recent motion
  kStaleOdometry,     // the odometry repeated its last reading: constant velocity instead
  kRejectedOdometry,  // the odometry step was implausible: constant velocity instead
  kNoOdometry,        // no odometry at this scan: constant velocity
};

struct PriorPose {
  Pose2 pose;  // base pose in the map frame
  PriorSource source = PriorSource::kNoOdometry;
  // With kRejectedOdometry, where the odometry step would have put the base: a matcher may
  // still try it, since the check judged it by stamps that can be wrong.
  std::optional<Pose2> rejected_odometry;
};

// The prior pose of each scan for a scan matcher, from odometry that real robots deliver late
// and wrong: readings that freeze for several scans and then catch up in one step, and
// isolated spikes. An odometry step is taken relative to the scan at which the odometry last
// delivered a trusted new reading (so the motion a stale stretch held back is placed where it
// belongs once it arrives), and checked against the constant-velocity prediction from the
// matcher's recent poses; a repeated reading, or a step that departs further than the robot
// can accelerate, gives the constant-velocity prediction instead. A step rejected once is
// kept as a second anchor, so an odometry frame that jumped for good (rather than a spike
// that returns) is trusted again from the next reading on.
class MotionPrior {
 public:
  explicit MotionPrior(const MotionPriorSettings& settings = {});

  // The prior of the scan at `time`, given the odometry pose at that scan (any frame). Call
  // commit() with the pose the matcher settled on before the next call.
  PriorPose predict(double time, const std::optional<Pose2>& odometry);
  // The base pose of the scan predict() was last called for.
  void commit(double time, const Pose2& pose);
  // Starts from `pose` (no velocity known yet): the map frame's origin.
  void reset(const Pose2& pose);

  size_t staleReadings() const { return stale_; }
  size_t rejectedReadings() const { return rejected_; }

 private:
  struct Anchor {
    Pose2 odometry;  // the reading
    Pose2 pose;      // the committed pose of the scan it arrived with
  };
  struct Stamped {
    double time = 0.0;
    Pose2 pose;
  };
  // The pose at `time` if the base kept its recent velocity; nullopt when that velocity is not
  // known (too few poses, or too long ago).
  std::optional<Pose2> constantVelocity(double time) const;
  bool plausible(const Pose2& candidate, const Pose2& predicted, double dt) const;

  MotionPriorSettings settings_;
  std::deque<Stamped> recent_;         // committed poses, newest last, spanning the velocity window
  bool recent_origin_only_ = false;    // recent_ holds the origin only, which has no stamp
  std::optional<Anchor> anchor_;       // the last trusted reading
  std::optional<Anchor> alternative_;  // the last rejected reading
  std::optional<Pose2> last_reading_;
  // What predict() decided, applied at commit().
  std::optional<Pose2> pending_reading_;
  bool pending_trusted_ = false;
  size_t stale_ = 0;
  size_t rejected_ = 0;
};

}  // namespace slamsim::core
