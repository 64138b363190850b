#include "slam_core/scan_matching/CorrelativeScanMatcher.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slamsim::core {

CorrelativeScanMatcher::CorrelativeScanMatcher(const CorrelativeSettings& settings)
    : settings_(settings) {}

void CorrelativeScanMatcher::setMap(const LocalMap2d& map) {
  const double res = settings_.resolution;
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x, max_x = -min_x,
         max_y = -min_x;
  for (size_t i = 0; i < map.size(); ++i) {
    min_x = std::min(min_x, map.point(i).x());
    min_y = std::min(min_y, map.point(i).y());
    max_x = std::max(max_x, map.point(i).x());
    max_y = std::max(max_y, map.point(i).y());
  }
  const double margin = 1.0 + settings_.linear_window;
  origin_x_ = min_x - margin;
  origin_y_ = min_y - margin;
  width_ = static_cast<int>(std::ceil((max_x - min_x + 2 * margin) / res));
  height_ = static_cast<int>(std::ceil((max_y - min_y + 2 * margin) / res));
  grid_.assign(static_cast<size_t>(width_) * height_, 0.0f);
  const int radius = static_cast<int>(std::ceil(3.0 * settings_.sigma / res));
  for (size_t i = 0; i < map.size(); ++i) {
    const double px = map.point(i).x(), py = map.point(i).y();
    const int c0 = static_cast<int>(std::floor((px - origin_x_) / res));
    const int r0 = static_cast<int>(std::floor((py - origin_y_) / res));
    for (int dr = -radius; dr <= radius; ++dr) {
      for (int dc = -radius; dc <= radius; ++dc) {
        const int c = c0 + dc, r = r0 + dr;
        if (c < 0 || r < 0 || c >= width_ || r >= height_) continue;
        const double cx = origin_x_ + (c + 0.5) * res - px, cy = origin_y_ + (r + 0.5) * res - py;
        const float v = static_cast<float>(
            std::exp(-(cx * cx + cy * cy) / (2 * settings_.sigma * settings_.sigma)));
        float& cell = grid_[static_cast<size_t>(r) * width_ + c];
        cell = std::max(cell, v);
      }
    }
  }
}

double CorrelativeScanMatcher::likelihood(double x, double y) const {
  const int c = static_cast<int>(std::floor((x - origin_x_) / settings_.resolution));
  const int r = static_cast<int>(std::floor((y - origin_y_) / settings_.resolution));
  if (c < 0 || r < 0 || c >= width_ || r >= height_) return 0.0;
  return grid_[static_cast<size_t>(r) * width_ + c];
}

Pose2 CorrelativeScanMatcher::match(const std::vector<Eigen::Vector2d>& points, const Pose2& guess,
                                    double* score) const {
  Pose2 best = guess;
  double best_score = -1.0;
  if (grid_.empty() || points.empty()) {
    if (score) *score = 0.0;
    return guess;
  }
  const int linear_steps =
      static_cast<int>(std::round(settings_.linear_window / settings_.resolution));
  const int angular_steps =
      static_cast<int>(std::round(settings_.angular_window / settings_.angular_step));
  std::vector<Eigen::Vector2d> rotated(points.size());
  for (int a = -angular_steps; a <= angular_steps; ++a) {
    const double yaw = guess.yaw + a * settings_.angular_step;
    const double c = std::cos(yaw), s = std::sin(yaw);
    for (size_t i = 0; i < points.size(); ++i) {
      rotated[i] = Eigen::Vector2d(c * points[i].x() - s * points[i].y(),
                                   s * points[i].x() + c * points[i].y());
    }
    for (int iy = -linear_steps; iy <= linear_steps; ++iy) {
      for (int ix = -linear_steps; ix <= linear_steps; ++ix) {
        const double tx = guess.x + ix * settings_.resolution,
                     ty = guess.y + iy * settings_.resolution;
        double sum = 0.0;
        for (const Eigen::Vector2d& p : rotated) sum += likelihood(p.x() + tx, p.y() + ty);
        // Strictly better only: ties keep the first candidate in search order (deterministic).
        if (sum > best_score) {
          best_score = sum;
          best = {tx, ty, normalizeAngle(yaw)};
        }
      }
    }
  }
  if (score) *score = best_score / static_cast<double>(points.size());
  return best;
}

}  // namespace slamsim::core
