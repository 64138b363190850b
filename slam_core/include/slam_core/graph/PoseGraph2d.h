#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "slam_core/geometry/Pose2.h"

namespace slamsim::core {

// A relative-pose constraint between two vertices of a PoseGraph2d.
struct PoseGraphEdge {
  int from = 0;
  int to = 0;
  // The pose of `to` seen from `from` (Pose2::between semantics).
  Pose2 measurement;
  // Inverse covariance of the error (dx, dy, dyaw) expressed in the measurement's frame, the
  // convention of g2o's EDGE_SE2: symmetric positive definite.
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
  // Loop closures are the edges a place recognizer may get wrong, so only they get the robust
  // loss; odometry edges stay quadratic.
  bool loop_closure = false;
};

// The information of an edge whose errors are independent: sigma_translation (m) on x and y,
// sigma_rotation (rad) on yaw.
Eigen::Matrix3d diagonalInformation(double sigma_translation, double sigma_rotation);

enum class RobustLoss { kNone, kHuber, kCauchy };

struct PoseGraphOptions {
  // Loss on the squared whitened residual s of each loop-closure edge. The scale is in units
  // of the whitened residual (sigmas). The default scale² is the 95 % chi-square bound for 3
  // degrees of freedom: Huber keeps full weight below it; Cauchy gives a closure there half its
  // weight, one at the mean chi2 of 3 about 70 %, and one 100 sigmas off less than 0.1 %.
  RobustLoss loop_closure_loss = RobustLoss::kCauchy;
  double loop_closure_loss_scale = 2.7955;
  // Cauchy only. Cauchy is not convex: from dead-reckoned poses whose drift puts true closures
  // hundreds of sigmas off it would reject them all and leave loops open. So optimize() first
  // solves with a scale wide enough to keep every closure, then narrows it stage by stage to
  // loop_closure_loss_scale. Costs several solves; false is safe only when the poses are
  // already near the optimum (e.g. a re-optimisation after edges with small residuals).
  bool graduated_loss = true;
  // Per solve (each graduated stage is one solve).
  int max_iterations = 100;
  // The vertex held constant to remove the gauge freedom (the graph's first pose by default).
  int fixed_vertex = 0;
};

// How well one loop-closure edge agrees with the optimised poses.
struct LoopClosureResidual {
  std::size_t edge_index = 0;  // index into PoseGraph2d::edges()
  double chi2 = 0.0;           // squared whitened residual after the optimisation
  // The loss derivative rho'(chi2): 1 = full weight, near 0 = treated as an outlier. This is
  // the weight iteratively reweighted least squares would give the edge at the solution.
  double weight = 1.0;
};

struct PoseGraphSummary {
  int iterations = 0;  // summed over the graduated stages
  // Ceres' cost, 0.5 * sum of rho(s) over all edges with the requested loss, before and after
  // (so the two compare even when graduated stages used wider scales in between).
  double initial_cost = 0.0;
  double final_cost = 0.0;
  // True when the last solve stopped on a convergence tolerance (not on max_iterations or a
  // failure), or when there was nothing to solve.
  bool converged = false;
  std::vector<LoopClosureResidual> loop_closures;  // in edge order
};

// An SE(2) pose graph: vertices are poses in a common world frame, edges relative-pose
// measurements. optimize() moves the vertices to the maximum-likelihood configuration
// (Levenberg–Marquardt via Ceres), single-threaded so the same graph gives the same bits.
class PoseGraph2d {
 public:
  // Appends a vertex with its initial estimate; returns its id (0, 1, 2, ...).
  int addVertex(const Pose2& pose);
  // Adds a constraint. Throws std::invalid_argument if an id is unknown, from == to, or the
  // information is not symmetric positive definite.
  void addEdge(const PoseGraphEdge& edge);
  // Replaces a vertex's estimate (e.g. a new initial guess). Throws std::out_of_range.
  void setVertex(int id, const Pose2& pose);
  // Throws std::out_of_range for an unknown id.
  const Pose2& vertex(int id) const;

  std::size_t vertexCount() const { return vertices_.size(); }
  std::size_t edgeCount() const { return edges_.size(); }
  const std::vector<Pose2>& vertices() const { return vertices_; }
  const std::vector<PoseGraphEdge>& edges() const { return edges_; }

  // Optimises all vertices except options.fixed_vertex in place (yaw normalised to [-pi, pi)).
  // Vertices without edges stay where they are. Throws std::invalid_argument if fixed_vertex
  // is not a vertex of a non-empty graph or max_iterations < 0 or the loss scale is not positive.
  PoseGraphSummary optimize(const PoseGraphOptions& options = {});

 private:
  std::vector<Pose2> vertices_;
  std::vector<PoseGraphEdge> edges_;
};

}  // namespace slamsim::core
