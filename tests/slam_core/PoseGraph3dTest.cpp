#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include "TestGaussian.h"
#include "slam_core/graph/PoseGraph3d.h"

namespace slamsim::core {
namespace {

using test::Gaussian;

const Eigen::Vector3d kPrism(-0.08, 0.0, 0.32);
constexpr double kPrismSigma = 0.002;

Eigen::Isometry3d pose(const Eigen::Vector3d& t, double yaw, double pitch = 0.0,
                       double roll = 0.0) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
  out.translation() = t;
  return out;
}

// A 100 m drive with a keyframe every metre: weaving in the plane and climbing 2 %, heading
// along the path and pitched with the slope.
std::vector<Eigen::Isometry3d> truePath(int keyframes = 101) {
  std::vector<Eigen::Isometry3d> out;
  for (int i = 0; i < keyframes; ++i) {
    const double s = i;
    const Eigen::Vector3d p(s, 5.0 * std::sin(s / 15.0), 0.02 * s);
    const double yaw = std::atan2(std::cos(s / 15.0) / 3.0, 1.0);
    out.push_back(pose(p, yaw, -std::atan(0.02)));
  }
  return out;
}

double pathLength(const std::vector<Eigen::Isometry3d>& path) {
  double d = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    d += (path[i].translation() - path[i - 1].translation()).norm();
  }
  return d;
}

// Odometry edges that read every translation 1 % long, the dead-reckoned chain as the initial
// guess, and (when asked) ten prism observations per interval with 2 mm noise.
PoseGraph3d driftingGraph(const std::vector<Eigen::Isometry3d>& truth, bool prism) {
  PoseGraph3d graph;
  Eigen::Isometry3d dead_reckoned = truth[0];
  graph.addVertex(dead_reckoned);
  for (std::size_t i = 1; i < truth.size(); ++i) {
    Eigen::Isometry3d motion = truth[i - 1].inverse() * truth[i];
    motion.translation() *= 1.01;
    dead_reckoned = dead_reckoned * motion;
    graph.addVertex(dead_reckoned);
    RelativePoseEdge3d edge;
    edge.from = static_cast<int>(i - 1);
    edge.to = static_cast<int>(i);
    edge.measurement = motion;
    edge.information = diagonalInformation3d(0.01, 0.002);
    graph.addEdge(edge);
  }
  if (!prism) return graph;
  Gaussian noise(20261222);
  for (std::size_t i = 1; i < truth.size(); ++i) {
    for (int k = 0; k < 10; ++k) {
      PositionFactor3d f;
      f.from = static_cast<int>(i - 1);
      f.to = static_cast<int>(i);
      f.fraction = (k + 0.5) / 10.0;
      f.point_in_body = kPrism;
      f.measured = predictedPosition(f, truth[i - 1], truth[i]) +
                   Eigen::Vector3d(noise(kPrismSigma), noise(kPrismSigma), noise(kPrismSigma));
      f.information = Eigen::Matrix3d::Identity() / (kPrismSigma * kPrismSigma);
      graph.addPositionFactor(f);
    }
  }
  return graph;
}

double endError(const PoseGraph3d& graph, const std::vector<Eigen::Isometry3d>& truth) {
  const int last = static_cast<int>(truth.size()) - 1;
  return (graph.vertex(last).translation() - truth.back().translation()).norm();
}

TEST(PoseGraph3dTest, ChainWithExactEdgesStays) {
  const std::vector<Eigen::Isometry3d> truth = truePath(12);
  PoseGraph3d graph;
  for (const Eigen::Isometry3d& t : truth) graph.addVertex(t);
  for (std::size_t i = 1; i < truth.size(); ++i) {
    graph.addEdge({static_cast<int>(i - 1), static_cast<int>(i), truth[i - 1].inverse() * truth[i],
                   diagonalInformation3d(0.01, 0.001)});
  }
  const PoseGraph3dSummary summary = graph.optimize();
  EXPECT_LT(summary.final_cost, 1e-20);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const Eigen::Isometry3d v = graph.vertex(static_cast<int>(i));
    EXPECT_LT((v.translation() - truth[i].translation()).norm(), 1e-9) << i;
    EXPECT_LT(Eigen::AngleAxisd(v.rotation().transpose() * truth[i].rotation()).angle(), 1e-9);
  }
}

// The odometry's 1 % scale error puts the end a metre off; the prism alone brings it back to
// well under 0.05 % of the distance.
TEST(PoseGraph3dTest, PrismFactorsCorrectAScaleDrift) {
  const std::vector<Eigen::Isometry3d> truth = truePath();
  const double distance = pathLength(truth);
  PoseGraph3d odometry_only = driftingGraph(truth, false);
  odometry_only.optimize();
  EXPECT_NEAR(endError(odometry_only, truth) / distance, 0.01, 0.001);

  PoseGraph3d graph = driftingGraph(truth, true);
  const PoseGraph3dSummary summary = graph.optimize();
  EXPECT_TRUE(summary.converged);
  EXPECT_LT(endError(graph, truth) / distance, 0.0005);
  EXPECT_LT(endError(graph, truth), 0.01);
  for (std::size_t i = 0; i < truth.size(); i += 10) {
    const Eigen::Isometry3d v = graph.vertex(static_cast<int>(i));
    EXPECT_LT((v.translation() - truth[i].translation()).norm(), 0.01) << i;
  }
}

// One observation 5 m off (a reflection, a wrong target) gets almost no weight under Cauchy
// and moves no keyframe by more than 2 mm; without a robust loss it pulls its neighbours by
// decimetres.
TEST(PoseGraph3dTest, OutlierPrismObservationIsDownWeighted) {
  const std::vector<Eigen::Isometry3d> truth = truePath();
  PoseGraph3d clean = driftingGraph(truth, true);
  clean.optimize();
  PoseGraph3d graph = driftingGraph(truth, true);
  PositionFactor3d outlier = graph.positionFactors()[505];
  outlier.measured += Eigen::Vector3d(3.0, -4.0, 0.5);
  graph.addPositionFactor(outlier);
  const PoseGraph3dSummary summary = graph.optimize();
  ASSERT_EQ(summary.positions.size(), graph.positionFactors().size());
  EXPECT_LT(summary.positions.back().weight, 1e-4);
  double largest_shift = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const int id = static_cast<int>(i);
    largest_shift = std::max(
        largest_shift, (graph.vertex(id).translation() - clean.vertex(id).translation()).norm());
  }
  EXPECT_LT(largest_shift, 0.002);

  PoseGraph3d plain = driftingGraph(truth, true);
  plain.addPositionFactor(outlier);
  PoseGraph3dOptions quadratic;
  quadratic.position_loss = RobustLoss::kNone;
  plain.optimize(quadratic);
  EXPECT_GT((plain.vertex(50).translation() - clean.vertex(50).translation()).norm(), 0.01);
}

// The factor's body pose: 0 at `from`, 1 at `to`, between them lerp of the translation and
// slerp of the rotation, with each side's offset applied first.
TEST(PoseGraph3dTest, InterpolationWeightsBetweenKeyframes) {
  const Eigen::Isometry3d a = pose({0.0, 0.0, 0.0}, 0.0);
  const Eigen::Isometry3d b = pose({2.0, 0.0, 1.0}, M_PI / 2.0);
  PositionFactor3d f;
  f.point_in_body = Eigen::Vector3d(1.0, 0.0, 0.0);
  f.fraction = 0.0;
  EXPECT_LT((predictedPosition(f, a, b) - Eigen::Vector3d(1.0, 0.0, 0.0)).norm(), 1e-12);
  f.fraction = 1.0;
  EXPECT_LT((predictedPosition(f, a, b) - Eigen::Vector3d(2.0, 1.0, 1.0)).norm(), 1e-12);
  f.fraction = 0.5;  // halfway: (1, 0, 0.5), facing 45 degrees
  const Eigen::Vector3d half(1.0 + std::sqrt(0.5), std::sqrt(0.5), 0.5);
  EXPECT_LT((predictedPosition(f, a, b) - half).norm(), 1e-12);
  f.fraction = 0.25;
  const Eigen::Vector3d quarter(0.5 + std::cos(M_PI / 8.0), std::sin(M_PI / 8.0), 0.25);
  EXPECT_LT((predictedPosition(f, a, b) - quarter).norm(), 1e-12);
  const Eigen::Isometry3d mid = interpolatePose(a, b, 0.25);
  EXPECT_LT((mid * f.point_in_body - quarter).norm(), 1e-12);
  // Offsets: two estimates of the same body pose interpolate to that pose at any fraction.
  const Eigen::Isometry3d body = pose({1.2, 0.3, 0.4}, 0.7, 0.1);
  f.from_offset = a.inverse() * body;
  f.to_offset = b.inverse() * body;
  f.fraction = 0.3;
  EXPECT_LT((predictedPosition(f, a, b) - body * f.point_in_body).norm(), 1e-12);
}

// Odometry whose every step pitches 2 mrad too far bends the chain nose-down; the gravity
// measured at each keyframe (no positions at all) holds every attitude to its true tilt.
TEST(PoseGraph3dTest, GravityFactorsStopAPitchDrift) {
  const std::vector<Eigen::Isometry3d> truth = truePath(51);
  auto tilt = [](const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    const Eigen::Vector3d up_a = a.rotation().transpose() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d up_b = b.rotation().transpose() * Eigen::Vector3d::UnitZ();
    return std::acos(std::min(1.0, up_a.dot(up_b)));
  };
  auto build = [&](bool gravity) {
    PoseGraph3d graph;
    Eigen::Isometry3d dead_reckoned = truth[0];
    graph.addVertex(dead_reckoned);
    for (std::size_t i = 1; i < truth.size(); ++i) {
      Eigen::Isometry3d motion = truth[i - 1].inverse() * truth[i];
      motion.linear() = motion.linear() * Eigen::AngleAxisd(0.002, Eigen::Vector3d::UnitY());
      dead_reckoned = dead_reckoned * motion;
      graph.addVertex(dead_reckoned);
      graph.addEdge({static_cast<int>(i - 1), static_cast<int>(i), motion,
                     diagonalInformation3d(0.01, 0.002)});
    }
    for (std::size_t i = 0; gravity && i < truth.size(); ++i) {
      GravityFactor3d f;
      f.from = f.to = static_cast<int>(i);
      f.up_in_body = truth[i].rotation().transpose() * Eigen::Vector3d::UnitZ();
      f.sigma = 0.002;
      graph.addGravityFactor(f);
    }
    graph.optimize();
    return graph;
  };
  const PoseGraph3d drifting = build(false);
  EXPECT_GT(tilt(drifting.vertex(50), truth[50]), 0.09);
  const PoseGraph3d held = build(true);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    EXPECT_LT(tilt(held.vertex(static_cast<int>(i)), truth[i]), 0.002) << i;
  }
  GravityFactor3d bad;
  bad.up_in_body = Eigen::Vector3d(0.0, 0.0, 2.0);
  PoseGraph3d graph = build(false);
  EXPECT_THROW(graph.addGravityFactor(bad), std::invalid_argument);
}

TEST(PoseGraph3dTest, RejectsBadInput) {
  PoseGraph3d graph;
  graph.addVertex(Eigen::Isometry3d::Identity());
  graph.addVertex(pose({1.0, 0.0, 0.0}, 0.0));
  EXPECT_THROW(graph.addEdge({0, 0, Eigen::Isometry3d::Identity(), Matrix6d::Identity()}),
               std::invalid_argument);
  EXPECT_THROW(graph.addEdge({0, 2, Eigen::Isometry3d::Identity(), Matrix6d::Identity()}),
               std::invalid_argument);
  EXPECT_THROW(graph.addEdge({0, 1, Eigen::Isometry3d::Identity(), -Matrix6d::Identity()}),
               std::invalid_argument);
  PositionFactor3d f;
  f.to = 1;
  f.fraction = 1.5;
  EXPECT_THROW(graph.addPositionFactor(f), std::invalid_argument);
  f.fraction = 0.5;
  graph.addPositionFactor(f);
  f.to = 0;  // a factor on one vertex
  graph.addPositionFactor(f);
  PoseGraph3dOptions options;
  options.fixed_vertex = 2;
  EXPECT_THROW(graph.optimize(options), std::invalid_argument);
  options.fixed_vertex = -1;
  EXPECT_NO_THROW(graph.optimize(options));
  EXPECT_THROW(graph.vertex(2), std::out_of_range);
}

}  // namespace
}  // namespace slamsim::core
