#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/loop_closure/LoopClosureSettings.h"

namespace slamsim::core {

class BranchAndBoundMatcher;
class PathUncertainty;

// A scan to close loops from: node `node` of a pose graph and its points.
struct LoopClosureQuery {
  int node = 0;
  Pose2 sensor_in_node;                 // where the points' sensor sits on the node
  std::vector<Eigen::Vector2d> points;  // sensor frame
};

// An accepted loop closure: the pose of node `to` seen from node `from` (a submap's anchor),
// with the information matrix of its (dx, dy, dyaw) error, ready to be a pose-graph edge.
struct LoopClosureConstraint {
  int from = 0;
  int to = 0;
  Pose2 relative;
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
  double score = 0.0;  // the branch-and-bound score of the match
};

// What the searches did, for a pipeline's counters.
struct LoopClosureStats {
  int searches = 0;                // searches with at least one candidate
  int matches = 0;                 // candidates matched at or above the threshold
  int rejected_as_ambiguous = 0;   // matches with a rival too close in score (wide windows)
  int rejected_by_refinement = 0;  // matches that the ICP check turned down
  int matcher_builds = 0;          // branch-and-bound grids built (they are rebuilt on demand)
  double seconds = 0.0;            // wall clock spent searching
};

// Drops points farther than max_range from the sensor (sparse and noisy far away): what the
// search does to a query, and what a submap's points should get before they are handed over.
std::vector<Eigen::Vector2d> pointsWithinRange(const std::vector<Eigen::Vector2d>& points,
                                               double max_range);

// Loop-closure search against finished submaps, in the way of Cartographer's ConstraintBuilder:
// it keeps the submaps it is given, and for a query scan and the graph's current node poses
//   1. candidates: submaps old enough (min_keyframe_gap nodes) whose centre lies within the
//      search radius of the query's estimate, the radius widened by the uncertainty of the
//      submap relative to the query (PathUncertainty, when given: loop closures elsewhere do
//      not shrink it, a long corridor since the submap does not get lost), nearest first;
//   2. matching: branch-and-bound correlative search around the estimate (no good guess
//      needed), in a window of window_sigmas of that uncertainty, accepted at a score of
//      `threshold` — and, in a window wider than the floors, only with no rival pose within
//      ambiguity_margin of the score;
//   3. verification: point-to-line ICP against the submap's points from the match, kept when
//      it converges within max_refinement of the match (unless `verify` is off).
// The first candidate that passes all three gives the constraint. Deterministic: the same
// submaps, queries and poses give the same constraints.
class LoopClosureSearch {
 public:
  // `submap_resolution`: the spacing of the submaps' points (m), the cell of their grids.
  LoopClosureSearch(const LoopClosureSettings& settings, double submap_resolution);
  ~LoopClosureSearch();
  LoopClosureSearch(LoopClosureSearch&&) noexcept;
  LoopClosureSearch& operator=(LoopClosureSearch&&) noexcept;

  // A finished submap: its points in the frame of node `anchor`, `last` its newest node.
  // Submaps are given in the order they were finished.
  void addSubmap(int anchor, int last, std::vector<Eigen::Vector2d> points);

  struct Window {
    double linear = 0.0;   // m, half-width of the translation search
    double angular = 0.0;  // rad, half-width of the rotation search
  };
  struct Candidate {
    int submap = 0;  // index in addSubmap order
    Window window;   // the search window its uncertainty gives
  };

  // Step 1 alone: the submaps that search() would try, nearest first. node_poses[i] is node
  // i's global pose; `uncertainty` is relative to the query's node (none: the floor windows).
  std::vector<Candidate> candidates(const LoopClosureQuery& query,
                                    const std::vector<Pose2>& node_poses,
                                    const PathUncertainty* uncertainty = nullptr) const;
  // The three steps; the constraint of the first candidate accepted, if any. A query with
  // fewer than 20 points within max_range says too little about the place: nothing is tried.
  std::optional<LoopClosureConstraint> search(const LoopClosureQuery& query,
                                              const std::vector<Pose2>& node_poses,
                                              const PathUncertainty* uncertainty = nullptr);

  size_t submapCount() const { return submaps_.size(); }
  const LoopClosureStats& stats() const { return stats_; }

 private:
  struct Submap;
  struct Match {
    Pose2 sensor;  // the query's sensor pose in the submap's anchor frame
    double score = 0.0;
  };

  // The window for a submap anchored at node `anchor`.
  Window windowFor(int anchor, const PathUncertainty* uncertainty) const;
  // Steps 2 and 3 for one candidate; `points` are the query's within max_range.
  std::optional<LoopClosureConstraint> tryCandidate(const LoopClosureQuery& query,
                                                    const std::vector<Eigen::Vector2d>& points,
                                                    Submap& submap,
                                                    const std::vector<Pose2>& node_poses,
                                                    const Window& window);
  std::optional<Match> match(const std::vector<Eigen::Vector2d>& points, Submap& submap,
                             const Pose2& guess, const Window& window);
  // The match refined by ICP, or none when the refinement fails or moves it too far.
  std::optional<Pose2> verify(const std::vector<Eigen::Vector2d>& points, const Submap& submap,
                              const Pose2& matched);
  // The submap's branch-and-bound grids, built on demand; only the most recently used few are
  // kept, so memory stays flat however long the run (the grids are a pure function of the
  // submap's points: rebuilding one gives the same matches).
  const BranchAndBoundMatcher& matcherOf(Submap& submap);

  LoopClosureSettings settings_;
  double submap_resolution_;
  std::vector<std::unique_ptr<Submap>> submaps_;
  std::uint64_t matcher_uses_ = 0;  // clock of matcherOf(), for least-recently-used eviction
  int matchers_built_ = 0;          // submaps whose grids exist now
  LoopClosureStats stats_;
};

}  // namespace slamsim::core
