#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "slam_core/geometry/Pose2.h"

namespace slamsim::core {

struct BranchAndBoundSettings {
  double resolution = 0.05;  // m, likelihood grid cell and translation step
  double sigma = 0.05;       // m, Gaussian width of a map point's likelihood
  int depth = 7;             // levels of the max-grid stack; the top one bounds 2^(depth-1) cells
};

// One level h of the precomputed stack: cell (x, y) holds the max of the likelihood cells
// [x, x + 2^h) x [y, y + 2^h) (Hess et al. 2016, §IV-C), 255 standing for likelihood 1. Cells
// start at x, y = -pad = -(2^h - 1): a block that hangs over the low edge of the map still bounds
// the points it covers there.
struct MaxGrid {
  int pad = 0;
  int width = 0;   // cells per row, pad included
  int height = 0;  // rows, pad included
  std::vector<uint8_t> cells;

  // Value of the block starting at likelihood-grid cell (x, y); 0 outside the grid.
  uint8_t at(int x, int y) const {
    const int col = x + pad, row = y + pad;
    if (col < 0 || row < 0 || col >= width || row >= height) return 0;
    return cells[static_cast<size_t>(row) * width + col];
  }
};

// Poses a search leaves out: those within `linear` (m, in x and in y) and `angular` (rad) of
// `around`. Searching again with the best pose left out gives the best rival hypothesis, whose
// score tells how ambiguous the place is (a corridor of look-alike doors).
struct ExcludedPoses {
  Pose2 around;
  double linear = 0.0;
  double angular = 0.0;
};

// Angular search step of Hess et al. 2016 eq. (7): the rotation that moves the farthest scan
// point (at max_range) by one cell, acos(1 - r^2 / (2 d_max^2)).
double angularSearchStep(double resolution, double max_range);

// Global 2D scan matching for loop closure (Olson 2009; Hess et al. 2016, "Real-time loop closure
// in 2D LIDAR SLAM"): built once per submap, it finds the sensor pose of a scan anywhere in a wide
// window without a good guess. The score of a pose is the mean likelihood of the scan points on a
// grid blurred from the map points; a depth-first branch and bound over translations and yaws,
// bounded by the max-grid stack, returns the same pose as scoring every pose of the window, at a
// small fraction of the cost. Quantised to a cell and an angular step: refine the result with ICP.
// Memory: a byte per cell and level, about `depth` bytes per cell of the points' bounding box
// (4.8 MB for 40 x 40 m at 5 cm and depth 7). Searches are const and share no state: one matcher
// may serve several threads.
class BranchAndBoundMatcher {
 public:
  // Builds the likelihood grid from the map points (map frame) and the max-grid stack over it.
  explicit BranchAndBoundMatcher(const std::vector<Eigen::Vector2d>& map_points,
                                 const BranchAndBoundSettings& settings = {});

  // Best sensor pose for scan_points (sensor frame) among x = center.x + i r, y = center.y + j r
  // with |x - center.x|, |y - center.y| <= linear_window, and yaw = center.yaw + k step with
  // |yaw - center.yaw| <= angular_window (capped at pi), step the largest divisor of the window
  // not above eq. (7) for the scan's farthest point. Score: mean cell likelihood over the finite
  // points (points off the grid score 0). Ties go to the lowest (k, j, i). Returns false, leaving
  // result and score untouched, when no pose scores at least min_score (or the map or the scan is
  // empty).
  // With `excluded`, its poses are left out of the search.
  bool match(const std::vector<Eigen::Vector2d>& scan_points, const Pose2& center,
             double linear_window, double angular_window, double min_score, Pose2* result,
             double* score = nullptr, const ExcludedPoses* excluded = nullptr) const;

  // match() over the whole grid and every yaw: no guess at all.
  bool matchFullSearch(const std::vector<Eigen::Vector2d>& scan_points, double min_score,
                       Pose2* result, double* score = nullptr) const;

  // match() by scoring every pose of the window (slow): the reference the bounds are checked
  // against.
  bool matchExhaustive(const std::vector<Eigen::Vector2d>& scan_points, const Pose2& center,
                       double linear_window, double angular_window, double min_score, Pose2* result,
                       double* score = nullptr, const ExcludedPoses* excluded = nullptr) const;

  double resolution() const { return settings_.resolution; }
  int depth() const { return static_cast<int>(levels_.size()); }
  // Level 0 is the likelihood grid itself.
  const MaxGrid& level(int h) const { return levels_[static_cast<size_t>(h)]; }
  // Bytes held by the grids: what keeping this submap's matcher alive costs.
  size_t memoryBytes() const;

 private:
  bool search(const std::vector<Eigen::Vector2d>& scan_points, const Pose2& center,
              double linear_window, double angular_window, double min_score, bool exhaustive,
              Pose2* result, double* score, const ExcludedPoses* excluded) const;

  BranchAndBoundSettings settings_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();  // map-frame corner of likelihood cell (0, 0)
  std::vector<MaxGrid> levels_;
};

}  // namespace slamsim::core
