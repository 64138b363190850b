#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "slam_core/graph/PoseGraph2d.h"

namespace slamsim::core {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

// A relative-pose constraint between two vertices of a PoseGraph3d.
struct RelativePoseEdge3d {
  int from = 0;
  int to = 0;
  // The pose of `to` seen from `from`.
  Eigen::Isometry3d measurement = Eigen::Isometry3d::Identity();
  // Inverse covariance of the error (translation in `from`'s frame, then the rotation error's
  // small angles about the measurement's axes), the order of Ceres' pose_graph_3d example.
  Matrix6d information = Matrix6d::Identity();
};

// The information of an edge whose errors are independent: sigma_translation (m) on each axis,
// sigma_rotation (rad) about each axis.
Matrix6d diagonalInformation3d(double sigma_translation, double sigma_rotation);

// An absolute measurement of a point fixed on the body (a prism on its mast) at an instant
// between two vertices. The body's pose at that instant is taken as the SE(3) interpolation
// (slerp of the rotation, lerp of the translation) at `fraction` between two estimates of it:
// `from`'s pose times `from_offset` and `to`'s pose times `to_offset`. With identity offsets
// that is the interpolation between the two vertices themselves; a front end that knows how
// the body moved from each vertex to the instant passes that motion as the offset, so only
// the vertices' corrections are interpolated, not the path between them.
struct PositionFactor3d {
  int from = 0;
  int to = 0;             // may equal `from` (then fraction and to_offset are not used)
  double fraction = 0.0;  // in [0, 1]: 0 at `from`, 1 at `to`
  Eigen::Isometry3d from_offset = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d to_offset = Eigen::Isometry3d::Identity();
  Eigen::Vector3d point_in_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d measured = Eigen::Vector3d::Zero();  // world frame
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
};

// The direction of gravity measured in the body (an accelerometer's mean specific force,
// normalised, while the body is not accelerating) at an instant between two vertices, the
// body's attitude there interpolated as for PositionFactor3d. It makes roll and pitch
// absolute, which relative edges alone let drift.
struct GravityFactor3d {
  int from = 0;
  int to = 0;
  double fraction = 0.0;
  Eigen::Isometry3d from_offset = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d to_offset = Eigen::Isometry3d::Identity();
  Eigen::Vector3d up_in_body = Eigen::Vector3d::UnitZ();  // unit vector
  double sigma = 0.005;                                   // rad, on each of the tilt's two axes
};

// Where the factor's point is at the vertices' poses `from` and `to` (the factor's model).
Eigen::Vector3d predictedPosition(const PositionFactor3d& factor, const Eigen::Isometry3d& from,
                                  const Eigen::Isometry3d& to);
// SE(3) interpolation at `fraction` between two poses: slerp of the rotation (shortest arc),
// lerp of the translation.
Eigen::Isometry3d interpolatePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                  double fraction);

struct PoseGraph3dOptions {
  // Loss on each position factor's squared whitened residual s (absolute measurements are the
  // ones that can be gross outliers: a reflection, a wrong target); relative edges stay
  // quadratic. The default scale² is the 95 % chi-square bound for 3 degrees of freedom.
  RobustLoss position_loss = RobustLoss::kCauchy;
  double position_loss_scale = 2.7955;
  // Cauchy only: start with a scale wide enough to keep every factor and narrow it stage by
  // stage (graduated non-convexity), since a drifted initial guess puts true measurements
  // many sigmas off, where Cauchy alone would reject them.
  bool graduated_loss = true;
  int max_iterations = 100;  // per solve
  // The vertex held constant (-1: none; absolute factors then fix the gauge).
  int fixed_vertex = 0;
};

// How well one position factor agrees with the optimised poses.
struct PositionResidual {
  double chi2 = 0.0;    // squared whitened residual
  double weight = 1.0;  // the loss derivative rho'(chi2): near 0 = treated as an outlier
};

struct PoseGraph3dSummary {
  int iterations = 0;         // summed over the graduated stages
  double initial_cost = 0.0;  // 0.5 * sum rho(s) with the requested loss
  double final_cost = 0.0;
  bool converged = false;
  std::vector<PositionResidual> positions;  // in factor order
};

// An SE(3) pose graph: vertices are poses (translation, unit quaternion on Ceres'
// EigenQuaternionManifold) in a world frame, relative-pose edges between them and absolute
// position factors on interpolated body points, and gravity factors on interpolated attitudes.
// optimize() solves by Levenberg-Marquardt, single-threaded so that the same graph gives the same
// bits.
class PoseGraph3d {
 public:
  // Appends a vertex with its initial estimate; returns its id (0, 1, 2, ...).
  int addVertex(const Eigen::Isometry3d& pose);
  // Throw std::invalid_argument for an unknown id, from == to (edges), a fraction outside
  // [0, 1] or information that is not symmetric positive definite.
  void addEdge(const RelativePoseEdge3d& edge);
  void addPositionFactor(const PositionFactor3d& factor);
  // Throws std::invalid_argument as addPositionFactor, or for a non-positive sigma or an
  // up_in_body that is not a unit vector.
  void addGravityFactor(const GravityFactor3d& factor);
  // Throw std::out_of_range for an unknown id.
  void setVertex(int id, const Eigen::Isometry3d& pose);
  Eigen::Isometry3d vertex(int id) const;

  std::size_t vertexCount() const { return translations_.size(); }
  const std::vector<RelativePoseEdge3d>& edges() const { return edges_; }
  const std::vector<PositionFactor3d>& positionFactors() const { return positions_; }
  const std::vector<GravityFactor3d>& gravityFactors() const { return gravities_; }

  // Optimises every vertex but options.fixed_vertex in place. Throws std::invalid_argument for
  // a fixed_vertex that is not a vertex (nor -1), max_iterations < 0 or a non-positive scale.
  PoseGraph3dSummary optimize(const PoseGraph3dOptions& options = {});

 private:
  std::vector<Eigen::Vector3d> translations_;
  std::vector<Eigen::Quaterniond> rotations_;
  std::vector<RelativePoseEdge3d> edges_;
  std::vector<PositionFactor3d> positions_;
  std::vector<GravityFactor3d> gravities_;
};

}  // namespace slamsim::core
