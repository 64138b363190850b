#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "slam_core/graph/PathUncertainty.h"

namespace slamsim::core {
namespace {

// A winding chain: 30 steps of 0.5 m, turning 0.1 rad each, every edge with its own noise.
struct Chain {
  std::vector<Pose2> steps;
  std::vector<Eigen::Matrix3d> covariances;
  PoseGraph2d graph;

  Chain() {
    Pose2 pose;
    graph.addVertex(pose);
    for (int i = 0; i < 30; ++i) {
      const Pose2 step{0.5, 0.02 * (i % 3), 0.1};
      Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
      c(0, 0) = std::pow(0.01 + 0.001 * i, 2);
      c(1, 1) = std::pow(0.02, 2);
      c(2, 2) = std::pow(0.005 + 0.0002 * i, 2);
      c(0, 1) = c(1, 0) = 0.3 * std::sqrt(c(0, 0) * c(1, 1));
      pose = pose.compose(step);
      const int id = graph.addVertex(pose);
      PoseGraphEdge e;
      e.from = id - 1;
      e.to = id;
      e.measurement = step;
      e.information = c.inverse();
      graph.addEdge(e);
      steps.push_back(step);
      covariances.push_back(c);
    }
  }

  // Node j seen from node `source`, with edge i's step perturbed on the right by `delta`.
  Pose2 relative(int source, int j, int perturbed, const Pose2& delta) const {
    auto poseOf = [&](int node) {
      Pose2 p;
      for (int i = 0; i < node; ++i) {
        p = p.compose(steps[i]);
        if (i == perturbed) p = p.compose(delta);
      }
      return p;
    };
    return poseOf(source).between(poseOf(j));
  }

  // First-order covariance by finite differences: sum over the edges of J C J^T.
  Eigen::Matrix3d numericCovariance(int source, int j) const {
    const double eps = 1e-7;
    Eigen::Matrix3d total = Eigen::Matrix3d::Zero();
    const Pose2 base = relative(source, j, -1, {});
    for (int i = 0; i < static_cast<int>(steps.size()); ++i) {
      Eigen::Matrix3d jac;
      for (int d = 0; d < 3; ++d) {
        Pose2 delta;
        (d == 0 ? delta.x : d == 1 ? delta.y : delta.yaw) = eps;
        const Pose2 moved = relative(source, j, i, delta);
        jac.col(d) << (moved.x - base.x) / eps, (moved.y - base.y) / eps,
            normalizeAngle(moved.yaw - base.yaw) / eps;
      }
      total += jac * covariances[i] * jac.transpose();
    }
    return total;
  }
};

void expectCovarianceNear(const Eigen::Matrix3d& actual, const Eigen::Matrix3d& expected) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(actual(r, c), expected(r, c), 1e-6 * expected.norm() + 1e-12) << r << c;
    }
  }
}

TEST(PathUncertaintyTest, AlongAChainItIsTheFirstOrderPropagationForward) {
  const Chain chain;
  const PathUncertainty u(chain.graph, 0, 1e9);
  for (int j : {1, 2, 10, 30}) {
    ASSERT_TRUE(u.covariance(j)) << j;
    expectCovarianceNear(*u.covariance(j), chain.numericCovariance(0, j));
  }
  EXPECT_EQ(*u.positionSigma(0), 0.0);
}

TEST(PathUncertaintyTest, AlongAChainItIsTheFirstOrderPropagationBackward) {
  const Chain chain;
  const PathUncertainty u(chain.graph, 30, 1e9);
  for (int j : {29, 20, 5, 0}) {
    ASSERT_TRUE(u.covariance(j)) << j;
    expectCovarianceNear(*u.covariance(j), chain.numericCovariance(30, j));
  }
}

TEST(PathUncertaintyTest, ALoopClosureMakesTheFarEndOfTheChainCertainAgain) {
  Chain chain;
  const PathUncertainty open(chain.graph, 30, 1e9);
  PoseGraphEdge closure;
  closure.from = 0;
  closure.to = 30;
  closure.measurement = chain.graph.vertex(0).between(chain.graph.vertex(30));
  closure.information = diagonalInformation(0.05, 0.01);
  closure.loop_closure = true;
  chain.graph.addEdge(closure);
  const PathUncertainty closed(chain.graph, 30, 1e9);
  EXPECT_GT(*open.positionSigma(0), 0.3);
  // Through the closure: its own 5 cm (and the lever of its 1 cm rad heading noise).
  EXPECT_LT(*closed.positionSigma(0), 0.2);
  EXPECT_NEAR(*closed.headingSigma(0), 0.01, 1e-9);
  // Half way along the chain the closure helps less.
  EXPECT_GT(*closed.positionSigma(15), *closed.positionSigma(0));
  EXPECT_LE(*closed.positionSigma(15), *open.positionSigma(15));
}

TEST(PathUncertaintyTest, NodesBeyondTheBoundAreNotReached) {
  const Chain chain;
  const PathUncertainty u(chain.graph, 0, 0.01);  // 10 cm of position sigma
  EXPECT_TRUE(u.covariance(1));
  EXPECT_FALSE(u.covariance(30));
  EXPECT_FALSE(u.covariance(31));  // no such node
}

}  // namespace
}  // namespace slamsim::core
