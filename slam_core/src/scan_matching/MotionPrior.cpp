#include "slam_core/scan_matching/MotionPrior.h"

#include <cmath>

namespace slamsim::core {
namespace {

// Odometry that repeats its reading to the last digit has not been updated.
bool sameReading(const Pose2& a, const Pose2& b) {
  return a.x == b.x && a.y == b.y && a.yaw == b.yaw;
}

// The motion `step` scaled to `fraction` of itself, as a constant body velocity gives it.
Pose2 scaled(const Pose2& step, double fraction) {
  return {step.x * fraction, step.y * fraction, normalizeAngle(step.yaw) * fraction};
}

// Below this, a constant-velocity prediction is a robot at rest, whose odometry repeats its
// reading without being stale.
constexpr double kAtRestTranslation = 1e-3;  // m
constexpr double kAtRestRotation = 1e-3;     // rad

}  // namespace

MotionPrior::MotionPrior(const MotionPriorSettings& settings) : settings_(settings) {}

void MotionPrior::reset(const Pose2& pose) {
  *this = MotionPrior(settings_);
  recent_.push_back({0.0, pose});
  recent_origin_only_ = true;
}

std::optional<Pose2> MotionPrior::constantVelocity(double time) const {
  if (recent_.size() < 2 || recent_origin_only_) return std::nullopt;
  const Stamped& last = recent_.back();
  const double dt = time - last.time;
  if (dt > settings_.max_gap) return std::nullopt;
  // The newest pose at least a velocity window older than the last.
  const Stamped* old = nullptr;
  for (const Stamped& s : recent_) {
    if (last.time - s.time >= settings_.velocity_window) old = &s;
  }
  if (old == nullptr) return std::nullopt;
  const double span = last.time - old->time;
  if (span > settings_.max_gap) return std::nullopt;
  return last.pose.compose(scaled(old->pose.between(last.pose), std::max(0.0, dt) / span));
}

bool MotionPrior::plausible(const Pose2& candidate, const Pose2& predicted, double dt) const {
  const Pose2 d = predicted.between(candidate);
  const double half_dt2 = 0.5 * dt * dt;
  return std::hypot(d.x, d.y) <=
             settings_.tolerance_translation + settings_.max_acceleration * half_dt2 &&
         std::abs(normalizeAngle(d.yaw)) <=
             settings_.tolerance_rotation + settings_.max_angular_acceleration * half_dt2;
}

PriorPose MotionPrior::predict(double time, const std::optional<Pose2>& odometry) {
  const std::optional<Pose2> predicted = constantVelocity(time);
  const Pose2 last = recent_.empty() ? Pose2{} : recent_.back().pose;
  const Pose2 fallback = predicted ? *predicted : last;
  pending_reading_.reset();
  pending_trusted_ = false;
  if (!odometry) return {fallback, PriorSource::kNoOdometry, std::nullopt};
  const bool repeated = last_reading_ && sameReading(*last_reading_, *odometry);
  last_reading_ = odometry;
  if (repeated) {
    const Pose2 motion = last.between(fallback);
    if (std::hypot(motion.x, motion.y) > kAtRestTranslation ||
        std::abs(motion.yaw) > kAtRestRotation) {
      ++stale_;
    }
    return {fallback, PriorSource::kStaleOdometry, std::nullopt};
  }
  pending_reading_ = odometry;
  if (!anchor_) {  // the first reading: nothing to check it against
    pending_trusted_ = true;
    return {fallback, PriorSource::kOdometry, std::nullopt};
  }
  const double dt = recent_.empty() ? 0.0 : time - recent_.back().time;
  for (const std::optional<Anchor>* a : {&anchor_, &alternative_}) {
    if (!*a) continue;
    const Pose2 candidate = (*a)->pose.compose((*a)->odometry.between(*odometry));
    if (!predicted || plausible(candidate, *predicted, dt)) {
      pending_trusted_ = true;
      return {candidate, PriorSource::kOdometry, std::nullopt};
    }
  }
  ++rejected_;
  return {fallback, PriorSource::kRejectedOdometry,
          anchor_->pose.compose(anchor_->odometry.between(*odometry))};
}

void MotionPrior::commit(double time, const Pose2& pose) {
  if (recent_origin_only_) {
    recent_.clear();
    recent_origin_only_ = false;
  }
  recent_.push_back({time, pose});
  // Keep one pose at least a velocity window old, and nothing older.
  while (recent_.size() > 2 && time - recent_[1].time >= settings_.velocity_window) {
    recent_.pop_front();
  }
  if (pending_reading_) {
    if (pending_trusted_) {
      anchor_ = Anchor{*pending_reading_, pose};
      alternative_.reset();
    } else {
      alternative_ = Anchor{*pending_reading_, pose};
    }
  }
  pending_reading_.reset();
}

}  // namespace slamsim::core
