#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "SyntheticRoom.h"
#include "slam_core/graph/PathUncertainty.h"
#include "slam_core/graph/PoseGraph2d.h"
#include "slam_core/loop_closure/LoopClosureSearch.h"
#include "slam_core/scan_matching/LocalMap2d.h"

namespace slamsim::core {
namespace {

constexpr double kResolution = 0.05;
// The submap of the fixtures: nodes 0..5, anchored at node 0.
constexpr int kAnchor = 0;
constexpr int kLast = 5;
constexpr int kQueryNode = 100;
const Pose2 kAnchorPose{1.5, 1.2, 0.3};
const Pose2 kQueryTruth{3.0, 2.6, 2.2};
// The query's estimate after drift: 20 cm and 0.1 rad off the truth.
const Pose2 kQueryEstimate{3.15, 2.47, 2.3};

// A round room of radius 2.5 m: a place unlike the synthetic room.
double castRoundRoom(double x, double y, double angle) {
  const double cx = 3.0, cy = 2.0, radius = 2.5;
  const double dx = std::cos(angle), dy = std::sin(angle);
  const double ox = x - cx, oy = y - cy;
  const double b = ox * dx + oy * dy;
  const double c = ox * ox + oy * oy - radius * radius;
  const double disc = b * b - c;
  if (disc < 0) return std::numeric_limits<double>::infinity();
  return -b + std::sqrt(disc);
}

std::vector<Eigen::Vector2d> roundRoomPoints(const Pose2& pose) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 360; ++i) {
    const double a = -M_PI + i * (2 * M_PI / 360);
    const double r = castRoundRoom(pose.x, pose.y, pose.yaw + a);
    points.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return points;
}

// Scans of the synthetic room from the submap's nodes, in the anchor's frame, at the submap's
// spacing: what a pose graph hands over when a submap is full.
std::vector<Eigen::Vector2d> roomSubmapPoints() {
  std::vector<Eigen::Vector2d> points;
  for (int i = kAnchor; i <= kLast; ++i) {
    const Pose2 node{kAnchorPose.x + 0.1 * i, kAnchorPose.y + 0.05 * i, kAnchorPose.yaw};
    const std::vector<Eigen::Vector2d> scan = test::sensorPoints(test::roomScanAt(node));
    const std::vector<Eigen::Vector2d> anchored = test::inMapFrame(scan, kAnchorPose.between(node));
    points.insert(points.end(), anchored.begin(), anchored.end());
  }
  return voxelDownsample(points, kResolution);
}

// The graph's node poses: the submap's where they were, the query's drifted.
std::vector<Pose2> nodePoses(const Pose2& query_estimate) {
  std::vector<Pose2> poses(kQueryNode + 1);
  for (int i = kAnchor; i <= kLast; ++i) {
    poses[i] = {kAnchorPose.x + 0.1 * i, kAnchorPose.y + 0.05 * i, kAnchorPose.yaw};
  }
  poses[kQueryNode] = query_estimate;
  return poses;
}

// How far the search sees the submap: from the query's estimate to the submap's centre.
double centreDistance() {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  const std::vector<Eigen::Vector2d> points = roomSubmapPoints();
  for (const Eigen::Vector2d& p : points) centre += p;
  centre /= static_cast<double>(points.size());
  return kQueryEstimate.distanceTo(kAnchorPose.compose({centre.x(), centre.y(), 0.0}));
}

LoopClosureQuery roomQuery(int node = kQueryNode) {
  LoopClosureQuery query;
  query.node = node;
  query.points = test::sensorPoints(test::roomScanAt(kQueryTruth));
  return query;
}

// A search that holds the room's submap.
LoopClosureSearch roomSearch(const LoopClosureSettings& settings = {}) {
  LoopClosureSearch search(settings, kResolution);
  search.addSubmap(kAnchor, kLast, roomSubmapPoints());
  return search;
}

// The submaps of candidates(), in order.
std::vector<int> submapsOf(const std::vector<LoopClosureSearch::Candidate>& candidates) {
  std::vector<int> out;
  for (const LoopClosureSearch::Candidate& c : candidates) out.push_back(c.submap);
  return out;
}

// A graph over nodePoses() whose only edge joins the anchor to the query node, with position
// noise `sigma` (and next to none on heading): the anchor is that uncertain relative to the
// query.
PoseGraph2d graphWithAnchorSigma(double sigma, const std::vector<Pose2>& poses) {
  PoseGraph2d graph;
  for (const Pose2& p : poses) graph.addVertex(p);
  PoseGraphEdge edge;
  edge.from = kAnchor;
  edge.to = kQueryNode;
  edge.measurement = poses[kAnchor].between(poses[kQueryNode]);
  edge.information = diagonalInformation(sigma, 1e-9);
  graph.addEdge(edge);
  return graph;
}

// The submap is no candidate, and a search tries nothing (no grids are built).
void expectNothingTried(LoopClosureSearch& search, const LoopClosureQuery& query,
                        const std::vector<Pose2>& poses) {
  EXPECT_TRUE(search.candidates(query, poses).empty());
  EXPECT_FALSE(search.search(query, poses).has_value());
  EXPECT_EQ(search.stats().searches, 0);
  EXPECT_EQ(search.stats().matcher_builds, 0);
}

TEST(LoopClosureSearchTest, RevisitWithADriftedEstimateIsFoundAtTheTrueRelativePose) {
  LoopClosureSettings settings;
  LoopClosureSearch search = roomSearch(settings);
  const std::optional<LoopClosureConstraint> c =
      search.search(roomQuery(), nodePoses(kQueryEstimate));
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->from, kAnchor);
  EXPECT_EQ(c->to, kQueryNode);
  const Pose2 truth = kAnchorPose.between(kQueryTruth);
  EXPECT_NEAR(c->relative.x, truth.x, 0.01);
  EXPECT_NEAR(c->relative.y, truth.y, 0.01);
  EXPECT_NEAR(normalizeAngle(c->relative.yaw - truth.yaw), 0.0, 0.005);
  EXPECT_GE(c->score, settings.threshold);
  EXPECT_DOUBLE_EQ(c->information(0, 0), 1.0 / (0.05 * 0.05));
  EXPECT_DOUBLE_EQ(c->information(2, 2), 1.0 / (0.01 * 0.01));
  EXPECT_EQ(search.stats().searches, 1);
  EXPECT_EQ(search.stats().matches, 1);
  EXPECT_EQ(search.stats().rejected_by_refinement, 0);
}

// The sensor's mount on the node: the constraint is between the nodes, not the sensors.
TEST(LoopClosureSearchTest, ConstraintIsBetweenNodesWhateverTheSensorMount) {
  LoopClosureSearch search = roomSearch();
  const Pose2 mount{0.2, -0.1, 0.05};
  LoopClosureQuery query = roomQuery();
  query.sensor_in_node = mount;
  // The node that carries the sensor at kQueryTruth.
  const Pose2 node_truth = kQueryTruth.compose(mount.inverse());
  const std::optional<LoopClosureConstraint> c =
      search.search(query, nodePoses(node_truth.compose({0.1, -0.1, -0.05})));
  ASSERT_TRUE(c.has_value());
  const Pose2 error = kAnchorPose.between(node_truth).between(c->relative);
  EXPECT_LT(std::hypot(error.x, error.y), 0.01);
  EXPECT_LT(std::abs(error.yaw), 0.005);
}

TEST(LoopClosureSearchTest, SubmapOutsideTheRadiusIsNotTried) {
  LoopClosureSettings settings;
  settings.search_radius = 0.9 * centreDistance();
  LoopClosureSearch search = roomSearch(settings);
  expectNothingTried(search, roomQuery(), nodePoses(kQueryEstimate));
}

// The radius and the window grow with the submap's uncertainty relative to the query: 3 sigma,
// the radius by what the window gains over its floor.
TEST(LoopClosureSearchTest, RadiusAndWindowGrowWithTheSubmapsUncertainty) {
  const double d = centreDistance();
  LoopClosureSettings settings;
  settings.search_radius = 0.5 * d;
  settings.max_linear_window = 10.0;
  LoopClosureSearch search = roomSearch(settings);
  const std::vector<Pose2> poses = nodePoses(kQueryEstimate);
  const double certain = 0.1, uncertain = (settings.linear_window + 0.6 * d) / 3.0;
  const PoseGraph2d near_graph = graphWithAnchorSigma(certain, poses);
  const PathUncertainty near(near_graph, kQueryNode, 1e9);
  EXPECT_TRUE(search.candidates(roomQuery(), poses, &near).empty());
  const PoseGraph2d far_graph = graphWithAnchorSigma(uncertain, poses);
  const PathUncertainty far(far_graph, kQueryNode, 1e9);
  const std::vector<LoopClosureSearch::Candidate> found =
      search.candidates(roomQuery(), poses, &far);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].window.linear, 3.0 * *far.positionSigma(kAnchor), 1e-12);
  EXPECT_NEAR(found[0].window.linear, settings.linear_window + 0.6 * d, 1e-3);
  EXPECT_EQ(found[0].window.angular, settings.angular_window);  // heading certain: the floor
}

TEST(LoopClosureSearchTest, WindowsStayBetweenTheirFloorsAndCaps) {
  LoopClosureSettings settings;
  settings.search_radius = 100.0;
  LoopClosureSearch search = roomSearch(settings);
  const std::vector<Pose2> poses = nodePoses(kQueryEstimate);
  const PoseGraph2d graph = graphWithAnchorSigma(50.0, poses);
  const PathUncertainty huge(graph, kQueryNode, 1e9);
  const PathUncertainty bounded(graph, kQueryNode, 1.0);  // the anchor lies beyond its bound
  for (const PathUncertainty* u : {&huge, &bounded}) {
    const std::vector<LoopClosureSearch::Candidate> found =
        search.candidates(roomQuery(), poses, u);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].window.linear, settings.max_linear_window);
  }
  const std::vector<LoopClosureSearch::Candidate> floor = search.candidates(roomQuery(), poses);
  ASSERT_EQ(floor.size(), 1u);
  EXPECT_EQ(floor[0].window.linear, settings.linear_window);
  EXPECT_EQ(floor[0].window.angular, settings.angular_window);
}

// Two copies of the room 8 m apart: a window wide enough to hold both finds two equal poses,
// so the place is ambiguous; a window around the estimate holds one.
TEST(LoopClosureSearchTest, AWideSearchWithAnEqualRivalIsAmbiguous) {
  std::vector<Eigen::Vector2d> twin_rooms = roomSubmapPoints();
  for (const Eigen::Vector2d& p : roomSubmapPoints()) {
    // The point in the world, 8 m along x, back in the anchor's frame.
    const Pose2 world = kAnchorPose.compose({p.x(), p.y(), 0.0});
    const Pose2 copy = kAnchorPose.between({world.x + 8.0, world.y, 0.0});
    twin_rooms.emplace_back(copy.x, copy.y);
  }
  LoopClosureSettings settings;
  settings.search_radius = 100.0;
  settings.max_linear_window = 10.0;
  LoopClosureSearch search(settings, kResolution);
  search.addSubmap(kAnchor, kLast, twin_rooms);
  const std::vector<Pose2> poses = nodePoses(kQueryEstimate);
  const PoseGraph2d graph = graphWithAnchorSigma(3.0, poses);  // a 9 m window
  const PathUncertainty uncertain(graph, kQueryNode, 1e9);
  EXPECT_FALSE(search.search(roomQuery(), poses, &uncertain).has_value());
  EXPECT_EQ(search.stats().matches, 1);
  EXPECT_EQ(search.stats().rejected_as_ambiguous, 1);
  const std::optional<LoopClosureConstraint> c = search.search(roomQuery(), poses);
  ASSERT_TRUE(c.has_value());
  const Pose2 truth = kAnchorPose.between(kQueryTruth);
  EXPECT_NEAR(c->relative.x, truth.x, 0.01);
  EXPECT_NEAR(c->relative.y, truth.y, 0.01);
}

// Without verification the branch-and-bound pose stands: on its search grid around the guess.
TEST(LoopClosureSearchTest, WithoutVerificationTheSearchPoseIsTheClosure) {
  LoopClosureSettings settings;
  settings.verify = false;
  LoopClosureSearch search = roomSearch(settings);
  const std::vector<Pose2> poses = nodePoses(kQueryEstimate);
  const std::optional<LoopClosureConstraint> c = search.search(roomQuery(), poses);
  ASSERT_TRUE(c.has_value());
  const Pose2 guess = kAnchorPose.between(kQueryEstimate);
  const double cells_x = (c->relative.x - guess.x) / kResolution;
  const double cells_y = (c->relative.y - guess.y) / kResolution;
  EXPECT_NEAR(cells_x, std::round(cells_x), 1e-6);
  EXPECT_NEAR(cells_y, std::round(cells_y), 1e-6);
  const Pose2 truth = kAnchorPose.between(kQueryTruth);
  EXPECT_NEAR(c->relative.x, truth.x, kResolution);
  EXPECT_NEAR(c->relative.y, truth.y, kResolution);
  EXPECT_EQ(search.stats().rejected_by_refinement, 0);
}

TEST(LoopClosureSearchTest, SubmapTooRecentIsNotTried) {
  LoopClosureSettings settings;
  settings.min_keyframe_gap = 40;
  LoopClosureSearch search = roomSearch(settings);
  std::vector<Pose2> recent = nodePoses(kQueryEstimate);
  recent[kLast + 39] = kQueryEstimate;
  expectNothingTried(search, roomQuery(kLast + 39), recent);
  recent[kLast + 40] = kQueryEstimate;
  EXPECT_EQ(submapsOf(search.candidates(roomQuery(kLast + 40), recent)), std::vector<int>{0});
}

// Nearest first, and no more than max_candidates.
TEST(LoopClosureSearchTest, CandidatesAreTheNearestFew) {
  LoopClosureSettings settings;
  settings.max_candidates = 2;
  LoopClosureSearch search(settings, kResolution);
  // Three copies of the submap; the graph puts their anchors at different distances.
  for (int i = 0; i < 3; ++i) search.addSubmap(i, i, roomSubmapPoints());
  std::vector<Pose2> poses = nodePoses(kQueryEstimate);
  poses[0] = kAnchorPose.compose({-3.0, 0.0, 0.0});
  poses[1] = kAnchorPose;
  poses[2] = kAnchorPose.compose({-1.0, 0.0, 0.0});
  EXPECT_EQ(submapsOf(search.candidates(roomQuery(), poses)), (std::vector<int>{1, 2}));
}

TEST(LoopClosureSearchTest, ScanOfAnotherRoomIsRejectedByTheThreshold) {
  LoopClosureSearch search = roomSearch();
  LoopClosureQuery query = roomQuery();
  query.points = roundRoomPoints(kQueryTruth);
  EXPECT_EQ(search.candidates(query, nodePoses(kQueryEstimate)).size(), 1u);
  EXPECT_FALSE(search.search(query, nodePoses(kQueryEstimate)).has_value());
  EXPECT_EQ(search.stats().searches, 1);
  EXPECT_EQ(search.stats().matches, 0);
  EXPECT_EQ(search.stats().matcher_builds, 1);
}

TEST(LoopClosureSearchTest, PointsWithinRangeKeepsTheNearOnesInOrder) {
  const std::vector<Eigen::Vector2d> points{{1, 0}, {0, 20}, {-3, 4}, {10, 10}};
  const std::vector<Eigen::Vector2d> near = pointsWithinRange(points, 5.0);
  ASSERT_EQ(near.size(), 2u);
  EXPECT_EQ(near[0], Eigen::Vector2d(1, 0));
  EXPECT_EQ(near[1], Eigen::Vector2d(-3, 4));
}

}  // namespace
}  // namespace slamsim::core
