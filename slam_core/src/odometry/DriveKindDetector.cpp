#include "slam_core/odometry/DriveKindDetector.h"

#include <algorithm>
#include <cmath>

namespace slamsim::core {
namespace {

// +1 or -1 for an increment that drives mostly forwards or backwards, 0 for one that moves
// mostly sideways (strafing sets no direction, so its windows are not cut short).
int directionOf(const Pose2& d) {
  if (std::abs(d.x) < 0.5 * std::hypot(d.x, d.y)) return 0;
  return d.x > 0.0 ? 1 : -1;
}

}  // namespace

void DriveKindDetector::add(const Pose2& delta) {
  if (decided_) return;
  const int direction = directionOf(delta);
  // A chord across a reversal says nothing about the direction of travel.
  if (direction != 0 && direction_ != 0 && direction != direction_) resetWindow();
  if (direction_ == 0) direction_ = direction;
  window_ = window_.compose(delta);
  heading_ += delta.yaw;
  lowest_ = std::min(lowest_, heading_);
  highest_ = std::max(highest_, heading_);
  const double chord = std::hypot(window_.x, window_.y);
  if (chord >= kWindow) closeWindow(chord);
}

void DriveKindDetector::closeWindow(double chord) {
  const double travel =
      direction_ < 0 ? std::atan2(-window_.y, -window_.x) : std::atan2(window_.y, window_.x);
  // How far the travel points outside the headings passed through (all of them after a full
  // turn), up to square to them.
  const double half_range = 0.5 * (highest_ - lowest_);
  const double off = std::abs(normalizeAngle(travel - 0.5 * (lowest_ + highest_))) - half_range;
  const double outside = highest_ - lowest_ >= 2.0 * M_PI ? 0.0 : std::clamp(off, 0.0, M_PI_2);
  travel_ += chord;
  sideways_ += chord * std::sin(outside);
  resetWindow();
  if (++windows_ < kWindows) return;
  decided_ = sideways_ <= kSidewaysShare * travel_ ? DriveKind::kDifferential : DriveKind::kMecanum;
}

void DriveKindDetector::resetWindow() {
  window_ = Pose2{};
  heading_ = lowest_ = highest_ = 0.0;
  direction_ = 0;
}

}  // namespace slamsim::core
