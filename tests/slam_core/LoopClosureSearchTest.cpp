#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "SyntheticRoom.h"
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

// The submap is no candidate, and a search tries nothing (no grids are built).
void expectNothingTried(LoopClosureSearch& search, const LoopClosureQuery& query,
                        const std::vector<Pose2>& poses) {
  EXPECT_TRUE(search.candidates(query, poses).empty());
  EXPECT_FALSE(search.search(query, poses).has_value());
  EXPECT_EQ(search.stats().searches, 0);
  EXPECT_EQ(search.stats().matcher_builds, 0);
}

// A radius of half the distance to the submap, growing 5 cm per m travelled.
LoopClosureSettings growingRadius(double distance) {
  LoopClosureSettings settings;
  settings.search_radius = 0.5 * distance;
  settings.radius_growth = 0.05;
  return settings;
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
  settings.radius_growth = 0.0;
  LoopClosureSearch search = roomSearch(settings);
  expectNothingTried(search, roomQuery(), nodePoses(kQueryEstimate));
}

// The radius grows with the distance travelled since the last closure (the drift grows).
TEST(LoopClosureSearchTest, RadiusGrowsWithTheDistanceTravelled) {
  const double d = centreDistance();
  LoopClosureSearch search = roomSearch(growingRadius(d));
  LoopClosureQuery query = roomQuery();
  query.travelled = 5.0 * d;  // a radius of 0.75 d
  EXPECT_TRUE(search.candidates(query, nodePoses(kQueryEstimate)).empty());
  query.travelled = 20.0 * d;  // 1.5 d
  EXPECT_EQ(search.candidates(query, nodePoses(kQueryEstimate)), std::vector<int>{0});
}

TEST(LoopClosureSearchTest, SubmapTooRecentIsNotTried) {
  LoopClosureSettings settings;
  settings.min_keyframe_gap = 40;
  LoopClosureSearch search = roomSearch(settings);
  std::vector<Pose2> recent = nodePoses(kQueryEstimate);
  recent[kLast + 39] = kQueryEstimate;
  expectNothingTried(search, roomQuery(kLast + 39), recent);
  recent[kLast + 40] = kQueryEstimate;
  EXPECT_EQ(search.candidates(roomQuery(kLast + 40), recent), std::vector<int>{0});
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
  EXPECT_EQ(search.candidates(roomQuery(), poses), (std::vector<int>{1, 2}));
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

// An accepted closure resets the growth: the next search starts from the base radius again.
TEST(LoopClosureSearchTest, AcceptedClosureResetsTheGrowth) {
  const double d = centreDistance();
  LoopClosureSearch search = roomSearch(growingRadius(d));
  LoopClosureQuery query = roomQuery();
  query.travelled = 20.0 * d;
  ASSERT_TRUE(search.search(query, nodePoses(kQueryEstimate)).has_value());
  query.travelled = 25.0 * d;  // 5 d since the closure: a radius of 0.75 d
  EXPECT_TRUE(search.candidates(query, nodePoses(kQueryEstimate)).empty());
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
