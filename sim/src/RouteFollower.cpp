#include "sim/RouteFollower.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace slamsim::sim {
namespace {

constexpr double kYawGain = 2.0;             // 1/s, heading error to yaw rate
constexpr double kGoalGain = 1.5;            // 1/s, final approach position gain
constexpr double kCornerAngle = 0.35;        // rad; sharper turns get a corner speed limit
constexpr double kCornerSpeedFactor = 0.35;  // fraction of cruise speed through a right angle
constexpr double kRestSpeed = 0.002;         // m/s below which the robot counts as standing

}  // namespace

RouteFollower::RouteFollower(const RouteSpec& spec, const core::Pose2& start) : spec_(spec) {
  if (spec.waypoints.empty()) throw std::invalid_argument("route needs at least one waypoint");
  const Eigen::Vector2d origin(start.x, start.y);
  path_.push_back(origin);
  auto append = [this](const Eigen::Vector2d& p) {
    if ((p - path_.back()).norm() > 1e-9) path_.push_back(p);
  };
  std::vector<std::pair<size_t, double>> stop_vertices;  // path vertex, dwell
  for (int lap = 0; lap < std::max(1, spec.laps); ++lap) {
    for (size_t w = 0; w < spec.waypoints.size(); ++w) {
      append(spec.waypoints[w]);
      for (const RouteCheckpoint& c : spec.checkpoints) {
        if (c.waypoint == static_cast<int>(w))
          stop_vertices.emplace_back(path_.size() - 1, c.dwell);
      }
    }
    if (spec.closed) append(origin);
  }
  if (path_.size() < 2) path_.push_back(origin);  // a route that stays put
  arc_.push_back(0.0);
  for (size_t i = 1; i < path_.size(); ++i)
    arc_.push_back(arc_.back() + (path_[i] - path_[i - 1]).norm());
  hold_yaw_ = spec.fixed_yaw.value_or(start.yaw);
  for (const auto& [vertex, dwell] : stop_vertices) {
    // The goal itself needs no checkpoint: the route ends there.
    if (vertex == 0 || vertex + 1 >= path_.size()) continue;
    stops_.push_back(arc_[vertex]);
    stop_dwell_.push_back(dwell);
  }
}

double RouteFollower::nextStop() const {
  return stops_done_ < stops_.size() ? stops_[stops_done_] : arc_.back();
}

size_t RouteFollower::segmentAt(double s) const {
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), s);
  const size_t i = static_cast<size_t>(std::max<std::ptrdiff_t>(1, it - arc_.begin())) - 1;
  return std::min(i, path_.size() - 2);
}

Eigen::Vector2d RouteFollower::pointAt(double s) const {
  s = std::clamp(s, 0.0, arc_.back());
  const size_t i = segmentAt(s);
  const double len = arc_[i + 1] - arc_[i];
  const double u = len > 0.0 ? (s - arc_[i]) / len : 0.0;
  return path_[i] + u * (path_[i + 1] - path_[i]);
}

double RouteFollower::project(const Eigen::Vector2d& p) {
  // Search the current and the next few segments only: a closed route passes the same place
  // twice, and progress must not jump to a later lap.
  double best_distance = std::numeric_limits<double>::infinity();
  double best_s = progress_;
  size_t best_segment = segment_;
  const size_t last = std::min(path_.size() - 2, segment_ + 2);
  for (size_t i = segment_; i <= last; ++i) {
    const Eigen::Vector2d a = path_[i];
    const Eigen::Vector2d ab = path_[i + 1] - a;
    const double len2 = ab.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double distance = (a + u * ab - p).norm();
    const double s = arc_[i] + u * std::sqrt(len2);
    if (distance < best_distance - 1e-12 && s >= progress_ - 1e-9) {
      best_distance = distance;
      best_s = s;
      best_segment = i;
    }
  }
  segment_ = best_segment;
  progress_ = std::max(progress_, best_s);
  return progress_;
}

double RouteFollower::cornerSpeedLimit(double s) const {
  // Speed allowed now so that the robot can brake to the corner speed of each sharp vertex
  // ahead (v^2 = v_c^2 + 2 a d).
  double limit = spec_.speed;
  for (size_t i = segmentAt(s) + 1; i + 1 < path_.size(); ++i) {
    const double ahead = arc_[i] - s;
    if (ahead > spec_.speed * spec_.speed / (2.0 * spec_.acceleration) + spec_.lookahead) break;
    const Eigen::Vector2d in = (path_[i] - path_[i - 1]).normalized();
    const Eigen::Vector2d out = (path_[i + 1] - path_[i]).normalized();
    const double turn = std::acos(std::clamp(in.dot(out), -1.0, 1.0));
    if (turn < kCornerAngle) continue;
    const double corner =
        spec_.speed * std::max(0.1, 1.0 - (1.0 - kCornerSpeedFactor) * turn / (M_PI / 2.0));
    const double distance = std::max(0.0, ahead - spec_.lookahead);
    limit = std::min(limit, std::sqrt(corner * corner + 2.0 * spec_.acceleration * distance));
  }
  return limit;
}

core::Twist2 RouteFollower::update(const core::Pose2& pose, double dt) {
  if (dwell_left_ > 0.0) {
    // The dwell counts only while the robot is at rest: a real robot may still slide a few
    // centimetres after the command stops.
    const double moved = std::hypot(pose.x - dwell_pose_.x, pose.y - dwell_pose_.y);
    if (moved <= kRestSpeed * dt) dwell_left_ -= dt;
    dwell_pose_ = pose;
    if (dwell_left_ <= 1e-9) {
      dwell_left_ = 0.0;
      ++stops_done_;
    }
    velocity_.setZero();
    yaw_rate_ = 0.0;
    return {0.0, 0.0, 0.0};
  }
  const Eigen::Vector2d p(pose.x, pose.y);
  const double s = project(p);
  const double stop_s = nextStop();
  const bool at_checkpoint = stops_done_ < stops_.size();
  const Eigen::Vector2d stop_point = at_checkpoint ? pointAt(stop_s) : goal();
  const double to_stop = (stop_point - p).norm();
  const bool final_approach = stop_s - s <= spec_.lookahead;

  Eigen::Vector2d desired = Eigen::Vector2d::Zero();
  if (!finished_) {
    const Eigen::Vector2d target = final_approach ? stop_point : pointAt(s + spec_.lookahead);
    const Eigen::Vector2d heading = target - p;
    double speed = std::min({spec_.speed, cornerSpeedLimit(s),
                             std::sqrt(2.0 * spec_.acceleration * (stop_s - s + to_stop))});
    if (final_approach) speed = std::min(speed, kGoalGain * to_stop);
    if (heading.norm() > 1e-9) desired = speed * heading.normalized();
    if (final_approach && to_stop < spec_.goal_tolerance &&
        velocity_.norm() < spec_.acceleration * dt * 2.0) {
      desired.setZero();
      if (at_checkpoint) {
        dwell_left_ = stop_dwell_[stops_done_];
        dwell_pose_ = pose;
        velocity_.setZero();
        yaw_rate_ = 0.0;
        return {0.0, 0.0, 0.0};
      }
      finished_ = true;
    }
  }
  const Eigen::Vector2d change = desired - velocity_;
  const double max_change = spec_.acceleration * dt;
  velocity_ +=
      change.norm() > max_change ? Eigen::Vector2d(change.normalized() * max_change) : change;
  if (finished_) velocity_.setZero();

  double yaw_target = hold_yaw_;
  if (spec_.heading == HeadingMode::kAlongPath) {
    const size_t i = segmentAt(std::min(s + spec_.lookahead, arc_.back()));
    const Eigen::Vector2d tangent = path_[i + 1] - path_[i];
    if (tangent.norm() > 1e-9) yaw_target = std::atan2(tangent.y(), tangent.x());
    hold_yaw_ = yaw_target;
  }
  double desired_rate = finished_
                            ? 0.0
                            : std::clamp(kYawGain * core::normalizeAngle(yaw_target - pose.yaw),
                                         -spec_.yaw_rate, spec_.yaw_rate);
  const double max_rate_change = 2.0 * spec_.yaw_rate * dt;  // reach full rate in 0.5 s
  yaw_rate_ += std::clamp(desired_rate - yaw_rate_, -max_rate_change, max_rate_change);
  if (finished_) yaw_rate_ = 0.0;

  // World-frame velocity into the body frame.
  const double c = std::cos(pose.yaw);
  const double sn = std::sin(pose.yaw);
  return {c * velocity_.x() + sn * velocity_.y(), -sn * velocity_.x() + c * velocity_.y(),
          yaw_rate_};
}

}  // namespace slamsim::sim
