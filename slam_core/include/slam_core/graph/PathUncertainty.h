#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "slam_core/graph/PoseGraph2d.h"

namespace slamsim::core {

// How uncertain each node of a pose graph is relative to one node (the robot's newest, say):
// the covariance of its pose seen from that node, propagated edge by edge (first order, the
// edges' own covariances) along the graph's least uncertain path — Dijkstra over the graph with
// the propagated position variance as the distance, the "Dijkstra projection" of Bosse et
// al.'s Atlas (2004). Loop closures shorten paths, so a place the robot closed a loop with is
// certain again while a place reached only along a long corridor is not, however recently the
// robot closed a loop with its own recent path. Geometry comes from the vertices' current
// estimates, uncertainty from the edges' information.
class PathUncertainty {
 public:
  // Expands from `source` until the position variance passes max_position_variance (m^2):
  // beyond that a caller treats every node alike, so their covariances are not needed.
  PathUncertainty(const PoseGraph2d& graph, int source, double max_position_variance);

  // The covariance of (x, y, yaw) of node `node` relative to the source (in the source's
  // frame); nullopt for a node beyond the bound or not connected.
  std::optional<Eigen::Matrix3d> covariance(int node) const;
  // The largest standard deviation of the node's position relative to the source (m), and of
  // its heading (rad); nullopt as covariance().
  std::optional<double> positionSigma(int node) const;
  std::optional<double> headingSigma(int node) const;

 private:
  std::vector<Eigen::Matrix3d> covariance_;
  std::vector<bool> reached_;
};

}  // namespace slamsim::core
