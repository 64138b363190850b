#include "slam_core/graph/PathUncertainty.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace slamsim::core {
namespace {

struct Step {
  int to = 0;
  Eigen::Matrix3d covariance;  // of the step's error, in the frame of the node it reaches
};

Eigen::Matrix3d rotation3(double yaw) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  r(0, 0) = std::cos(yaw);
  r(0, 1) = -std::sin(yaw);
  r(1, 0) = std::sin(yaw);
  r(1, 1) = std::cos(yaw);
  return r;
}

// Each edge both ways. An edge's error is a perturbation on the right of its step, in the
// frame of its `to` node; walked backwards, the same error is a perturbation of the inverse
// step in the frame of `from`: the step's adjoint carries it there (the sign does not matter
// to a covariance).
std::vector<std::vector<Step>> adjacency(const PoseGraph2d& graph) {
  const std::vector<Pose2>& poses = graph.vertices();
  std::vector<std::vector<Step>> out(poses.size());
  for (const PoseGraphEdge& e : graph.edges()) {
    const Eigen::Matrix3d forward = e.information.inverse();
    const Pose2 step = poses[e.from].between(poses[e.to]);
    Eigen::Matrix3d adjoint = rotation3(step.yaw);
    adjoint(0, 2) = step.y;
    adjoint(1, 2) = -step.x;
    out[e.from].push_back({e.to, forward});
    out[e.to].push_back({e.from, adjoint * forward * adjoint.transpose()});
  }
  return out;
}

// Moves the covariance of `from` (relative to the source, in the source's frame) to `to`
// through a step with error covariance `step_covariance` in `to`'s frame.
Eigen::Matrix3d propagate(const Eigen::Matrix3d& from_covariance, const Pose2& from,
                          const Pose2& to, const Eigen::Matrix3d& step_covariance) {
  // to = from ∘ step: the source-frame position of `to` moves with from's heading by the
  // lever arm (to - from) rotated a quarter turn.
  Eigen::Matrix3d j = Eigen::Matrix3d::Identity();
  j(0, 2) = -(to.y - from.y);
  j(1, 2) = to.x - from.x;
  const Eigen::Matrix3d r = rotation3(to.yaw);
  return j * from_covariance * j.transpose() + r * step_covariance * r.transpose();
}

}  // namespace

PathUncertainty::PathUncertainty(const PoseGraph2d& graph, int source,
                                 double max_position_variance) {
  const std::vector<Pose2>& poses = graph.vertices();
  const size_t n = poses.size();
  covariance_.assign(n, Eigen::Matrix3d::Zero());
  reached_.assign(n, false);
  if (source < 0 || static_cast<size_t>(source) >= n) return;
  const std::vector<std::vector<Step>> steps = adjacency(graph);
  // Relative poses in the source's frame, so the Jacobians need no global heading.
  std::vector<Pose2> relative(n);
  for (size_t i = 0; i < n; ++i) relative[i] = poses[source].between(poses[i]);
  std::vector<double> best(n, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;  // (position variance, node): ties by node id
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  best[source] = 0.0;
  open.push({0.0, source});
  while (!open.empty()) {
    const auto [cost, node] = open.top();
    open.pop();
    if (reached_[node] || cost > best[node]) continue;
    if (cost > max_position_variance) break;
    reached_[node] = true;
    for (const Step& s : steps[node]) {
      if (reached_[s.to]) continue;
      const Eigen::Matrix3d c =
          propagate(covariance_[node], relative[node], relative[s.to], s.covariance);
      const double variance = c(0, 0) + c(1, 1);
      if (variance < best[s.to]) {
        best[s.to] = variance;
        covariance_[s.to] = c;
        open.push({variance, s.to});
      }
    }
  }
}

std::optional<Eigen::Matrix3d> PathUncertainty::covariance(int node) const {
  if (node < 0 || static_cast<size_t>(node) >= reached_.size() || !reached_[node]) {
    return std::nullopt;
  }
  return covariance_[node];
}

std::optional<double> PathUncertainty::positionSigma(int node) const {
  const std::optional<Eigen::Matrix3d> c = covariance(node);
  if (!c) return std::nullopt;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(c->topLeftCorner<2, 2>());
  return std::sqrt(std::max(0.0, eigen.eigenvalues().maxCoeff()));
}

std::optional<double> PathUncertainty::headingSigma(int node) const {
  const std::optional<Eigen::Matrix3d> c = covariance(node);
  if (!c) return std::nullopt;
  return std::sqrt(std::max(0.0, (*c)(2, 2)));
}

}  // namespace slamsim::core
