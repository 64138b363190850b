#include "slam_core/eval/TrajectoryMetrics.h"

#include <Eigen/Core>
#include <cmath>

namespace slamsim::core {
namespace {

// Least-squares rigid alignment of the estimate onto the truth (2D Umeyama without scale).
Pose2 alignEstimateToTruth(const std::vector<PosePair>& pairs) {
  Eigen::Vector2d me = Eigen::Vector2d::Zero(), mt = Eigen::Vector2d::Zero();
  for (const PosePair& p : pairs) {
    me += Eigen::Vector2d(p.estimate.x, p.estimate.y);
    mt += Eigen::Vector2d(p.truth.x, p.truth.y);
  }
  me /= static_cast<double>(pairs.size());
  mt /= static_cast<double>(pairs.size());
  double sxx = 0.0, sxy = 0.0;
  for (const PosePair& p : pairs) {
    const Eigen::Vector2d e = Eigen::Vector2d(p.estimate.x, p.estimate.y) - me;
    const Eigen::Vector2d t = Eigen::Vector2d(p.truth.x, p.truth.y) - mt;
    sxx += e.dot(t);
    sxy += e.x() * t.y() - e.y() * t.x();
  }
  const double yaw = std::atan2(sxy, sxx);
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {mt.x() - (c * me.x() - s * me.y()), mt.y() - (s * me.x() + c * me.y()), yaw};
}

}  // namespace

TrajectoryErrors evaluateTrajectory(const std::vector<PosePair>& pairs) {
  TrajectoryErrors out;
  out.poses = pairs.size();
  if (pairs.empty()) return out;
  const Pose2 align = alignEstimateToTruth(pairs);
  double sq = 0.0, sq_aligned = 0.0, sq_x = 0.0, sq_y = 0.0, sq_yaw = 0.0;
  for (const PosePair& p : pairs) {
    const double e = p.estimate.distanceTo(p.truth);
    sq += e * e;
    sq_x += (p.estimate.x - p.truth.x) * (p.estimate.x - p.truth.x);
    sq_y += (p.estimate.y - p.truth.y) * (p.estimate.y - p.truth.y);
    const double yaw = std::remainder(p.estimate.yaw - p.truth.yaw, 2.0 * M_PI);
    sq_yaw += yaw * yaw;
    out.ate_max = std::max(out.ate_max, e);
    const double ea = align.compose(p.estimate).distanceTo(p.truth);
    sq_aligned += ea * ea;
  }
  out.ate_rmse = std::sqrt(sq / pairs.size());
  out.ate_rmse_aligned = std::sqrt(sq_aligned / pairs.size());
  out.ate_x_rmse = std::sqrt(sq_x / pairs.size());
  out.ate_y_rmse = std::sqrt(sq_y / pairs.size());
  out.yaw_rmse = std::sqrt(sq_yaw / pairs.size());

  // RPE per second: pairs (i, j) with t_j the first time >= t_i + 1 s.
  double rpe_sq = 0.0, rpe_rot_sq = 0.0;
  size_t rpe_n = 0;
  for (size_t i = 0, j = 0; i < pairs.size(); ++i) {
    if (j < i) j = i;
    while (j < pairs.size() && pairs[j].time < pairs[i].time + 1.0 - 1e-9) ++j;
    if (j >= pairs.size()) break;
    const Pose2 error = pairs[i]
                            .truth.between(pairs[j].truth)
                            .inverse()
                            .compose(pairs[i].estimate.between(pairs[j].estimate));
    rpe_sq += error.x * error.x + error.y * error.y;
    rpe_rot_sq += error.yaw * error.yaw;
    ++rpe_n;
  }
  if (rpe_n > 0) {
    out.rpe_per_s = std::sqrt(rpe_sq / rpe_n);
    out.rpe_rot_per_s = std::sqrt(rpe_rot_sq / rpe_n);
  }
  // RPE per metre: consecutive segments of 1 m of true path length.
  double error_sum = 0.0, length_sum = 0.0;
  size_t start = 0;
  double travelled = 0.0;
  for (size_t k = 1; k < pairs.size(); ++k) {
    travelled += pairs[k - 1].truth.distanceTo(pairs[k].truth);
    if (travelled >= 1.0) {
      const Pose2 error = pairs[start]
                              .truth.between(pairs[k].truth)
                              .inverse()
                              .compose(pairs[start].estimate.between(pairs[k].estimate));
      error_sum += std::hypot(error.x, error.y);
      length_sum += travelled;
      start = k;
      travelled = 0.0;
    }
  }
  if (length_sum > 0.0) out.rpe_per_m = error_sum / length_sum;
  return out;
}

MapAgreement compareMaps(const OccupancyRaster& estimate, const OccupancyRaster& truth) {
  using Cell = OccupancyRaster::Cell;
  MapAgreement out;
  const auto estimatedAt = [&](int c, int r) {
    return estimate.atPoint(truth.cellCenterX(c), truth.cellCenterY(r));
  };
  const auto near = [&](int c, int r, int radius, auto&& predicate) {
    for (int dr = -radius; dr <= radius; ++dr)
      for (int dc = -radius; dc <= radius; ++dc)
        if (truth.contains(c + dc, r + dr) && predicate(c + dc, r + dr)) return true;
    return false;
  };
  size_t precise = 0, recalled = 0, seen_walls = 0;
  for (int r = 0; r < truth.height(); ++r) {
    for (int c = 0; c < truth.width(); ++c) {
      const bool e_occ = estimatedAt(c, r) == Cell::kOccupied;
      const bool t_occ = truth.at(c, r) == Cell::kOccupied;
      if (e_occ) {
        ++out.estimated_occupied;
        precise += near(c, r, 1, [&](int a, int b) { return truth.at(a, b) == Cell::kOccupied; });
      }
      if (t_occ) {
        ++out.true_occupied;
        // Only a wall's surface can be observed: a true occupied cell next to true free space,
        // with free space mapped within two cells of it.
        const bool surface =
            near(c, r, 1, [&](int a, int b) { return truth.at(a, b) == Cell::kFree; });
        const bool seen = surface && near(c, r, 2, [&](int a, int b) {
                            return estimatedAt(a, b) == Cell::kFree;
                          });
        if (seen) {
          ++seen_walls;
          recalled +=
              near(c, r, 1, [&](int a, int b) { return estimatedAt(a, b) == Cell::kOccupied; });
        }
      }
    }
  }
  out.precision = out.estimated_occupied ? double(precise) / out.estimated_occupied : 0.0;
  out.recall = seen_walls ? double(recalled) / seen_walls : 0.0;
  // With the tolerance, matched estimate cells and matched true cells stand for the overlap.
  const double tp = 0.5 * (precise + recalled);
  const double fp = static_cast<double>(out.estimated_occupied - precise);
  const double fn = static_cast<double>(seen_walls - recalled);
  out.iou = tp + fp + fn > 0.0 ? tp / (tp + fp + fn) : 0.0;
  return out;
}

}  // namespace slamsim::core
