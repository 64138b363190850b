#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include "TestGaussian.h"
#include "slam_core/graph/PoseGraph2d.h"

namespace slamsim::core {
namespace {

using test::Gaussian;

constexpr int kPoses = 40;
constexpr double kRadius = 5.0;
constexpr double kOdometrySigmaXy = 0.005;
constexpr double kOdometrySigmaYaw = 0.002;
constexpr double kClosureSigma = 0.001;

Eigen::Matrix3d diagonalInformation(double sigma_xy, double sigma_yaw) {
  return Eigen::Vector3d(1.0 / (sigma_xy * sigma_xy), 1.0 / (sigma_xy * sigma_xy),
                         1.0 / (sigma_yaw * sigma_yaw))
      .asDiagonal();
}

// A robot driving once round a circle, heading along the tangent. Odometry is noisy and biased
// (it under-reads the turn), the initial guess is the dead-reckoned chain, and three closures
// carry the exact relative poses.
struct CircleLoop {
  std::vector<Pose2> truth;
  PoseGraph2d graph;

  CircleLoop() {
    for (int i = 0; i < kPoses; ++i) {
      const double angle = 2.0 * M_PI * i / kPoses;
      truth.push_back({kRadius * std::cos(angle), kRadius * std::sin(angle),
                       normalizeAngle(angle + M_PI / 2.0)});
    }
    Gaussian noise(20240611);
    Pose2 dead_reckoned = truth[0];
    graph.addVertex(dead_reckoned);
    for (int i = 0; i + 1 < kPoses; ++i) {
      Pose2 odometry = truth[i].between(truth[i + 1]);
      odometry.x += noise(kOdometrySigmaXy) + 0.01;
      odometry.y += noise(kOdometrySigmaXy);
      odometry.yaw += noise(kOdometrySigmaYaw) - 0.005;
      dead_reckoned = dead_reckoned.compose(odometry);
      graph.addVertex(dead_reckoned);
      graph.addEdge(
          {i, i + 1, odometry, diagonalInformation(kOdometrySigmaXy, kOdometrySigmaYaw), false});
    }
    addExactClosure(kPoses - 1, 0);
    addExactClosure(0, kPoses / 2);
    addExactClosure(kPoses / 4, 3 * kPoses / 4);
  }

  void addExactClosure(int from, int to) {
    graph.addEdge({from, to, truth[from].between(truth[to]),
                   diagonalInformation(kClosureSigma, kClosureSigma), true});
  }

  double maxPositionError() const {
    double worst = 0.0;
    for (int i = 0; i < kPoses; ++i) worst = std::max(worst, truth[i].distanceTo(graph.vertex(i)));
    return worst;
  }
  double maxYawError() const {
    double worst = 0.0;
    for (int i = 0; i < kPoses; ++i) {
      worst = std::max(worst, std::abs(normalizeAngle(truth[i].yaw - graph.vertex(i).yaw)));
    }
    return worst;
  }
};

TEST(PoseGraph2dTest, SingleEdgeMovesTheFreeVertexOntoTheMeasurement) {
  PoseGraph2d graph;
  graph.addVertex({1.0, 2.0, 0.5});
  graph.addVertex({0.0, 0.0, 0.0});
  const Pose2 measurement{1.5, -0.5, 0.3};
  graph.addEdge({0, 1, measurement, Eigen::Matrix3d::Identity(), false});
  const PoseGraphSummary summary = graph.optimize();
  const Pose2 expected = Pose2{1.0, 2.0, 0.5}.compose(measurement);
  EXPECT_NEAR(graph.vertex(1).x, expected.x, 1e-9);
  EXPECT_NEAR(graph.vertex(1).y, expected.y, 1e-9);
  EXPECT_NEAR(graph.vertex(1).yaw, expected.yaw, 1e-9);
  EXPECT_TRUE(summary.converged);
  EXPECT_GT(summary.iterations, 0);
  EXPECT_LT(summary.final_cost, 1e-15);
  EXPECT_GT(summary.initial_cost, summary.final_cost);
}

TEST(PoseGraph2dTest, YawResidualWrapsAcrossPi) {
  // The measured turn carries vertex 1 across +pi; its initial guess sits just past -pi, only
  // 0.22 rad from the answer. An unwrapped residual would see 6.5 rad instead.
  PoseGraph2d graph;
  graph.addVertex({0.0, 0.0, 3.0});
  graph.addVertex({0.0, 0.0, -3.1});
  graph.addEdge({0, 1, {0.0, 0.0, 0.4}, Eigen::Matrix3d::Identity(), false});
  const PoseGraphSummary summary = graph.optimize();
  const double gap = normalizeAngle(3.4) - -3.1;
  EXPECT_NEAR(summary.initial_cost, 0.5 * gap * gap, 1e-12);
  EXPECT_NEAR(graph.vertex(1).yaw, normalizeAngle(3.4), 1e-9);
}

TEST(PoseGraph2dTest, ParallelEdgesGiveTheInformationWeightedMean) {
  // Two measurements of the same forward step, x = 1 with information 1 and x = 2 with
  // information 3: the least-squares answer is (1*1 + 3*2) / 4 = 1.75.
  PoseGraph2d graph;
  graph.addVertex({});
  graph.addVertex({});
  graph.addEdge({0, 1, {1.0, 0.0, 0.0}, Eigen::Matrix3d::Identity(), false});
  graph.addEdge({0, 1, {2.0, 0.0, 0.0}, 3.0 * Eigen::Matrix3d::Identity(), false});
  graph.optimize();
  EXPECT_NEAR(graph.vertex(1).x, 1.75, 1e-6);
  EXPECT_NEAR(graph.vertex(1).y, 0.0, 1e-6);
  EXPECT_NEAR(graph.vertex(1).yaw, 0.0, 1e-6);
}

TEST(PoseGraph2dTest, InformationIsInTheMeasurementFrame) {
  // g2o's convention: the error is m⁻¹ ∘ (a⁻¹ ∘ b), so with a measured quarter turn the
  // information's y entry weighs the error along a's x axis. Two measurements of the forward
  // step, x = 1 with (ixx, iyy) = (1, 3) and x = 2 with (3, 1), give (3*1 + 1*2) / 4 = 1.25;
  // information taken in a's frame would give 1.75.
  PoseGraph2d graph;
  graph.addVertex({});
  graph.addVertex({});
  graph.addEdge({0, 1, {1.0, 0.0, M_PI / 2}, Eigen::Vector3d(1, 3, 1).asDiagonal(), false});
  graph.addEdge({0, 1, {2.0, 0.0, M_PI / 2}, Eigen::Vector3d(3, 1, 1).asDiagonal(), false});
  graph.optimize();
  EXPECT_NEAR(graph.vertex(1).x, 1.25, 1e-6);
  EXPECT_NEAR(graph.vertex(1).y, 0.0, 1e-6);
  EXPECT_NEAR(graph.vertex(1).yaw, M_PI / 2, 1e-6);
}

TEST(PoseGraph2dTest, LoopClosuresRemoveTheOdometryDrift) {
  CircleLoop loop;
  const double chain_error = loop.maxPositionError();
  const PoseGraphSummary summary = loop.graph.optimize();
  EXPECT_TRUE(summary.converged);
  ASSERT_EQ(summary.loop_closures.size(), 3u);
  for (const LoopClosureResidual& closure : summary.loop_closures) {
    EXPECT_TRUE(loop.graph.edges()[closure.edge_index].loop_closure);
    EXPECT_GT(closure.weight, 0.9);
  }
  EXPECT_GT(chain_error, 1.0);
  EXPECT_LT(loop.maxPositionError(), 0.06);
  EXPECT_LT(loop.maxPositionError(), chain_error / 15.0);
  EXPECT_LT(loop.maxYawError(), 0.01);
}

// A place recognizer's mistake: vertices a quarter-circle apart "seen" 3 m off and turned.
void addFalseClosure(PoseGraph2d& graph) {
  graph.addEdge({5, 15, {0.5, 3.0, 2.0}, diagonalInformation(kClosureSigma, kClosureSigma), true});
}

PoseGraphSummary optimizeWithFalseClosure(CircleLoop& loop, RobustLoss loss) {
  addFalseClosure(loop.graph);
  PoseGraphOptions options;
  options.loop_closure_loss = loss;
  return loop.graph.optimize(options);
}

TEST(PoseGraph2dTest, RobustLossDownWeightsAFalseClosure) {
  CircleLoop clean;
  clean.graph.optimize();

  CircleLoop loop;
  addFalseClosure(loop.graph);
  const std::size_t false_edge = loop.graph.edgeCount() - 1;
  const PoseGraphSummary summary = loop.graph.optimize();
  EXPECT_TRUE(summary.converged);
  // The result is the clean graph's, as if the false closure were not there.
  for (int i = 0; i < kPoses; ++i) {
    EXPECT_LT(loop.graph.vertex(i).distanceTo(clean.graph.vertex(i)), 0.005) << i;
  }
  EXPECT_LT(loop.maxPositionError(), 0.06);
  ASSERT_EQ(summary.loop_closures.size(), 4u);
  for (const LoopClosureResidual& closure : summary.loop_closures) {
    if (closure.edge_index == false_edge) {
      EXPECT_LT(closure.weight, 0.01);
      EXPECT_GT(closure.chi2, 1e4);
    } else {
      EXPECT_GT(closure.weight, 0.9);
    }
  }
}

TEST(PoseGraph2dTest, WithoutRobustLossAFalseClosureDistortsTheGraph) {
  CircleLoop loop;
  const PoseGraphSummary summary = optimizeWithFalseClosure(loop, RobustLoss::kNone);
  EXPECT_GT(loop.maxPositionError(), 1.0);
  ASSERT_EQ(summary.loop_closures.size(), 4u);
  for (const LoopClosureResidual& closure : summary.loop_closures) {
    EXPECT_EQ(closure.weight, 1.0);
  }
}

TEST(PoseGraph2dTest, HuberLossAlsoDownWeightsAFalseClosure) {
  // Huber is convex, so it needs no graduation, but it bounds a false closure's pull rather
  // than removing it: the result is between the quadratic and the Cauchy one.
  CircleLoop loop;
  const PoseGraphSummary summary = optimizeWithFalseClosure(loop, RobustLoss::kHuber);
  ASSERT_EQ(summary.loop_closures.size(), 4u);
  EXPECT_LT(summary.loop_closures.back().weight, 0.01);
  EXPECT_LT(loop.maxPositionError(), 0.3);
}

TEST(PoseGraph2dTest, UngraduatedCauchyLeavesADriftedLoopOpen) {
  // Why graduated_loss exists: from the dead-reckoned chain every true closure is hundreds of
  // sigmas off, and Cauchy at its final scale treats them all as outliers.
  CircleLoop loop;
  const double chain_error = loop.maxPositionError();
  PoseGraphOptions options;
  options.graduated_loss = false;
  const PoseGraphSummary summary = loop.graph.optimize(options);
  EXPECT_GT(loop.maxPositionError(), 0.5 * chain_error);
  for (const LoopClosureResidual& closure : summary.loop_closures) {
    EXPECT_LT(closure.weight, 0.1);
  }
}

TEST(PoseGraph2dTest, FixedVertexStaysPut) {
  CircleLoop loop;
  const Pose2 first = loop.graph.vertex(0);
  loop.graph.optimize();
  EXPECT_EQ(loop.graph.vertex(0).x, first.x);
  EXPECT_EQ(loop.graph.vertex(0).y, first.y);
  EXPECT_EQ(loop.graph.vertex(0).yaw, first.yaw);

  PoseGraphOptions options;
  options.fixed_vertex = 7;
  const Pose2 seventh = loop.graph.vertex(7);
  loop.graph.optimize(options);
  EXPECT_EQ(loop.graph.vertex(7).x, seventh.x);
  EXPECT_EQ(loop.graph.vertex(7).y, seventh.y);
  EXPECT_EQ(loop.graph.vertex(7).yaw, seventh.yaw);
}

TEST(PoseGraph2dTest, SameGraphGivesBitwiseEqualPoses) {
  CircleLoop a;
  CircleLoop b;
  addFalseClosure(a.graph);
  addFalseClosure(b.graph);
  const PoseGraphSummary sa = a.graph.optimize();
  const PoseGraphSummary sb = b.graph.optimize();
  for (int i = 0; i < kPoses; ++i) {
    EXPECT_EQ(a.graph.vertex(i).x, b.graph.vertex(i).x) << i;
    EXPECT_EQ(a.graph.vertex(i).y, b.graph.vertex(i).y) << i;
    EXPECT_EQ(a.graph.vertex(i).yaw, b.graph.vertex(i).yaw) << i;
  }
  EXPECT_EQ(sa.final_cost, sb.final_cost);
  EXPECT_EQ(sa.iterations, sb.iterations);
}

TEST(PoseGraph2dTest, RejectsBadEdgesAndOptions) {
  PoseGraph2d graph;
  graph.addVertex({});
  graph.addVertex({});
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  EXPECT_THROW(graph.addEdge({0, 2, {}, identity, false}), std::invalid_argument);
  EXPECT_THROW(graph.addEdge({-1, 1, {}, identity, false}), std::invalid_argument);
  EXPECT_THROW(graph.addEdge({1, 1, {}, identity, false}), std::invalid_argument);
  Eigen::Matrix3d indefinite = identity;
  indefinite(2, 2) = -1.0;
  EXPECT_THROW(graph.addEdge({0, 1, {}, indefinite, false}), std::invalid_argument);
  Eigen::Matrix3d asymmetric = identity;
  asymmetric(0, 1) = 0.5;
  EXPECT_THROW(graph.addEdge({0, 1, {}, asymmetric, false}), std::invalid_argument);
  EXPECT_EQ(graph.edgeCount(), 0u);
  EXPECT_THROW(graph.vertex(2), std::out_of_range);
  EXPECT_THROW(graph.setVertex(-1, {}), std::out_of_range);
  PoseGraphOptions options;
  options.fixed_vertex = 2;
  EXPECT_THROW(graph.optimize(options), std::invalid_argument);
}

TEST(PoseGraph2dTest, GraphWithoutEdgesIsLeftAlone) {
  PoseGraph2d graph;
  graph.addVertex({1.0, 2.0, 3.0});
  const PoseGraphSummary summary = graph.optimize();
  EXPECT_TRUE(summary.converged);
  EXPECT_EQ(summary.iterations, 0);
  EXPECT_EQ(graph.vertex(0).x, 1.0);
  EXPECT_TRUE(PoseGraph2d().optimize().loop_closures.empty());
}

}  // namespace
}  // namespace slamsim::core
