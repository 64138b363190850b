#include "slam_core/rbpf/RbpfScanMatcher.h"

#include <cmath>
#include <limits>

namespace slamsim::core {

RbpfScan RbpfScan::prepare(const LidarScan& scan, const Pose2& laser_in_base,
                           double max_usable_range, double max_range, double resolution,
                           const std::optional<Twist2>& base_velocity) {
  RbpfScan out;
  out.laser_in_base = laser_in_base;
  const bool deskew = base_velocity && scan.beam_time.size() == scan.ranges.size();
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (!std::isfinite(r) || r < scan.range_min || r >= max_range) continue;
    const double angle = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const double used = std::min(r, max_usable_range);
    Eigen::Vector2d p(used * std::cos(angle), used * std::sin(angle));
    if (deskew && scan.beam_time[i] != 0.0) {
      // Where the laser was when this beam fired, seen from where it was at beam 0.
      const Pose2 at = sensorMotion(*base_velocity, scan.beam_time[i], laser_in_base);
      const Pose2 end = at.compose({p.x(), p.y(), 0.0});
      p = {end.x, end.y};
    }
    if (r > max_usable_range) {
      out.cut.push_back(p);
      continue;
    }
    out.hits.push_back(p);
    // sqrt(2) cells back, as GMapping does: far enough to leave the end cell in any direction.
    const double back = std::sqrt(2.0) * resolution, length = p.norm();
    out.in_front.push_back(length > back ? Eigen::Vector2d(p * (1.0 - back / length))
                                         : Eigen::Vector2d::Zero());
  }
  return out;
}

template <class Visit>
void RbpfScanMatcher::matchBeams(const SharedTileMap& map, const Pose2& base_pose,
                                 const RbpfScan& scan, Visit&& visit) const {
  const Pose2 laser = base_pose.compose(scan.laser_in_base);
  const double c = std::cos(laser.yaw), s = std::sin(laser.yaw);
  const int k = settings_.kernel_size;
  const double occupied = settings_.occ_thresh;
  const size_t stride = static_cast<size_t>(settings_.lskip) + 1;
  for (size_t i = 0; i < scan.hits.size(); i += stride) {
    const Eigen::Vector2d& p = scan.hits[i];
    const Eigen::Vector2d& q = scan.in_front[i];
    const double ex = laser.x + c * p.x() - s * p.y();
    const double ey = laser.y + s * p.x() + c * p.y();
    const int hx = map.cellOf(ex), hy = map.cellOf(ey);
    // The cell in front of a real surface is free.
    int fdx = map.cellOf(laser.x + c * q.x() - s * q.y()) - hx;
    int fdy = map.cellOf(laser.y + s * q.x() + c * q.y()) - hy;
    if (fdx == 0 && fdy == 0) {
      // Rounding kept the point in the end cell: step back along the beam's main axis.
      const double bx = laser.x - ex, by = laser.y - ey;
      (std::fabs(bx) >= std::fabs(by) ? fdx : fdy) =
          (std::fabs(bx) >= std::fabs(by) ? bx : by) > 0.0 ? 1 : -1;
    }
    double best = std::numeric_limits<double>::infinity();
    const auto consider = [&](const HitCell* cell, const HitCell* front) {
      if (!cell || cell->hits <= occupied * cell->visits) return;
      if (front && front->hits > occupied * front->visits) return;
      const double mx = cell->sum_x / cell->hits - ex, my = cell->sum_y / cell->hits - ey;
      best = std::min(best, mx * mx + my * my);
    };
    // Most kernels lie inside one tile: index it directly instead of looking up every cell.
    const int reach = k + std::max(std::abs(fdx), std::abs(fdy));
    const int in_x = hx & (SharedTileMap::kTileSize - 1),
              in_y = hy & (SharedTileMap::kTileSize - 1);
    if (in_x >= reach && in_y >= reach && in_x < SharedTileMap::kTileSize - reach &&
        in_y < SharedTileMap::kTileSize - reach) {
      const SharedTileMap::Tile* tile = map.findTile(hx, hy);
      if (tile) {
        const HitCell* centre = &(*tile)[in_y * SharedTileMap::kTileSize + in_x];
        const int front_offset = fdy * SharedTileMap::kTileSize + fdx;
        for (int dx = -k; dx <= k; ++dx) {
          for (int dy = -k; dy <= k; ++dy) {
            const HitCell* cell = centre + dy * SharedTileMap::kTileSize + dx;
            consider(cell, cell + front_offset);
          }
        }
      }
    } else {
      for (int dx = -k; dx <= k; ++dx) {
        for (int dy = -k; dy <= k; ++dy) {
          consider(map.find(hx + dx, hy + dy), map.find(hx + dx + fdx, hy + dy + fdy));
        }
      }
    }
    visit(std::isfinite(best), best);
  }
}

double RbpfScanMatcher::score(const SharedTileMap& map, const Pose2& base_pose,
                              const RbpfScan& scan) const {
  double total = 0.0;
  matchBeams(map, base_pose, scan, [&](bool found, double d2) {
    if (found) total += std::exp(-d2 / settings_.sigma);
  });
  return total;
}

double RbpfScanMatcher::logLikelihood(const SharedTileMap& map, const Pose2& base_pose,
                                      const RbpfScan& scan) const {
  double total = 0.0;
  const double no_hit = -0.5 / settings_.lsigma;
  matchBeams(map, base_pose, scan,
             [&](bool found, double d2) { total += found ? -d2 / settings_.lsigma : no_hit; });
  return total;
}

Pose2 RbpfScanMatcher::optimize(const SharedTileMap& map, const Pose2& initial,
                                const RbpfScan& scan, double* best_score) const {
  Pose2 current = initial;
  double current_score = score(map, current, scan);
  double linear = settings_.lstep, angular = settings_.astep;
  int refinements = 0;
  double previous_score = -1.0;
  // Each round tries one step in each of the six directions from the best pose so far and
  // moves to the best of them; a round without gain halves the steps.
  while (current_score > previous_score || refinements < settings_.iterations) {
    if (previous_score >= current_score) {
      ++refinements;
      linear *= 0.5;
      angular *= 0.5;
    }
    previous_score = current_score;
    Pose2 best = current;
    const Pose2 moves[6] = {{linear, 0, 0},  {-linear, 0, 0}, {0, linear, 0},
                            {0, -linear, 0}, {0, 0, angular}, {0, 0, -angular}};
    for (const Pose2& m : moves) {
      const Pose2 candidate{current.x + m.x, current.y + m.y, normalizeAngle(current.yaw + m.yaw)};
      const double candidate_score = score(map, candidate, scan);
      if (candidate_score > current_score) {
        current_score = candidate_score;
        best = candidate;
      }
    }
    current = best;
  }
  if (best_score) *best_score = current_score;
  return current;
}

void RbpfScanMatcher::insert(SharedTileMap& map, const Pose2& base_pose, const RbpfScan& scan) {
  const Pose2 laser = base_pose.compose(scan.laser_in_base);
  const double c = std::cos(laser.yaw), s = std::sin(laser.yaw);
  const auto add = [&](const Eigen::Vector2d& p, bool hit) {
    map.addBeam(laser.x, laser.y, laser.x + c * p.x() - s * p.y(), laser.y + s * p.x() + c * p.y(),
                hit);
  };
  for (const Eigen::Vector2d& p : scan.hits) add(p, true);
  for (const Eigen::Vector2d& p : scan.cut) add(p, false);
}

}  // namespace slamsim::core
