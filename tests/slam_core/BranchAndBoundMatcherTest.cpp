#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "SyntheticRoom.h"
#include "slam_core/scan_matching/BranchAndBoundMatcher.h"

namespace slamsim::core {
namespace {

double maxRange(const std::vector<Eigen::Vector2d>& points) {
  double range = 0.0;
  for (const Eigen::Vector2d& p : points) range = std::max(range, p.norm());
  return range;
}

// Ray casting in an empty 3 x 3 m square: a place the 6 x 4 m room does not contain.
double castSquare(double x, double y, double angle) {
  const double dx = std::cos(angle), dy = std::sin(angle);
  double best = std::numeric_limits<double>::infinity();
  if (dx > 1e-12) best = std::min(best, (3.0 - x) / dx);
  if (dx < -1e-12) best = std::min(best, -x / dx);
  if (dy > 1e-12) best = std::min(best, (3.0 - y) / dy);
  if (dy < -1e-12) best = std::min(best, -y / dy);
  return best;
}

std::vector<Eigen::Vector2d> squareScanAt(const Pose2& pose, int beams) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < beams; ++i) {
    const double angle = -M_PI + 2 * M_PI * i / beams;
    const double range = castSquare(pose.x, pose.y, pose.yaw + angle);
    points.emplace_back(range * std::cos(angle), range * std::sin(angle));
  }
  return points;
}

// The submap: one 360-beam scan of the room from kMapPose. Loop-closure scans have 180 beams.
const Pose2 kMapPose{2.0, 2.0, 0.0};
// 1 m and 30 degrees away from the search centre kMapPose.
const Pose2 kTruth{2.8, 2.6, M_PI / 6};

std::vector<Eigen::Vector2d> roomMapPoints() {
  return test::inMapFrame(test::sensorPoints(test::roomScanAt(kMapPose, 360)), kMapPose);
}

std::vector<Eigen::Vector2d> roomScan(const Pose2& pose) {
  return test::sensorPoints(test::roomScanAt(pose, 180));
}

// Within one step of the matcher's search grid for this scan: a cell, and the angular step its
// farthest point sets.
void expectWithinOneStep(const Pose2& found, const Pose2& truth,
                         const BranchAndBoundMatcher& matcher,
                         const std::vector<Eigen::Vector2d>& scan) {
  const double resolution = matcher.resolution();
  const double angular_step = angularSearchStep(resolution, maxRange(scan));
  EXPECT_LE(std::abs(found.x - truth.x), resolution + 1e-9);
  EXPECT_LE(std::abs(found.y - truth.y), resolution + 1e-9);
  EXPECT_LE(std::abs(normalizeAngle(found.yaw - truth.yaw)), angular_step + 1e-9);
}

// Matches the room scan taken at kTruth around kMapPose, +-linear_window and +-60 degrees, and
// expects kTruth to within one search step; returns the match's score.
double expectMatchFindsTruth(double linear_window) {
  const BranchAndBoundMatcher matcher(roomMapPoints());
  const std::vector<Eigen::Vector2d> scan = roomScan(kTruth);
  Pose2 found;
  double score = 0.0;
  EXPECT_TRUE(matcher.match(scan, kMapPose, linear_window, M_PI / 3, 0.6, &found, &score));
  expectWithinOneStep(found, kTruth, matcher, scan);
  return score;
}

TEST(BranchAndBoundMatcherTest, FindsAPoseOneMetreAndThirtyDegreesFromTheCentre) {
  const double score = expectMatchFindsTruth(2.0);
  EXPECT_GE(score, 0.6);
  EXPECT_LE(score, 1.0);
}

TEST(BranchAndBoundMatcherTest, FullSearchFindsThePoseWithoutAGuess) {
  const BranchAndBoundMatcher matcher(roomMapPoints());
  const Pose2 truth{1.3, 3.1, -2.0};
  const std::vector<Eigen::Vector2d> scan = roomScan(truth);
  Pose2 found;
  double score = 0.0;
  ASSERT_TRUE(matcher.matchFullSearch(scan, 0.6, &found, &score));
  expectWithinOneStep(found, truth, matcher, scan);
  EXPECT_GE(score, 0.6);
}

TEST(BranchAndBoundMatcherTest, RejectsAScanOfADifferentRoom) {
  const BranchAndBoundMatcher matcher(roomMapPoints());
  const std::vector<Eigen::Vector2d> square = squareScanAt({1.4, 1.6, 0.4}, 180);
  Pose2 found{7.0, 7.0, 7.0};
  double score = 7.0;
  EXPECT_FALSE(matcher.matchFullSearch(square, 0.6, &found, &score));
  // Untouched on failure.
  EXPECT_EQ(found.x, 7.0);
  EXPECT_EQ(score, 7.0);
  // Its best fit anywhere, such as two walls laid on a corner of the room, stays well below what
  // the room's own scan reaches.
  double square_best = 0.0, room_best = 0.0;
  ASSERT_TRUE(matcher.matchFullSearch(square, 0.0, &found, &square_best));
  ASSERT_TRUE(matcher.match(roomScan(kTruth), kMapPose, 2.0, M_PI / 3, 0.0, &found, &room_best));
  EXPECT_LT(square_best, 0.6);
  EXPECT_GT(room_best - square_best, 0.2);
}

TEST(BranchAndBoundMatcherTest, EqualsAnExhaustiveSearchOnASmallWindow) {
  struct Case {
    int depth;
    Pose2 center;
    double linear_window, angular_window, min_score;
    std::vector<Eigen::Vector2d> scan;
  };
  const std::vector<Case> cases = {
      // The truth in the window: a sharp peak.
      {7, {2.6, 2.8, 0.4}, 0.5, 0.3, 0.0, roomScan(kTruth)},
      // The truth outside: a flat field of mediocre poses, where a loose bound would show.
      {7, {1.5, 1.5, -1.0}, 0.5, 0.3, 0.0, roomScan(kTruth)},
      // A scan from elsewhere: low scores, many ties.
      {7, {3.0, 2.0, 0.0}, 0.4, 0.2, 0.0, squareScanAt({1.4, 1.6, 0.4}, 180)},
      // Many top-level blocks of a shallow stack, and a bar only some poses reach.
      {3, {2.5, 2.5, 0.3}, 1.0, 0.2, 0.3, roomScan(kTruth)},
      // No stack at all: the search is the exhaustive one.
      {1, {2.7, 2.5, 0.5}, 0.2, 0.1, 0.0, roomScan(kTruth)},
      // Every yaw: a group clipped at the window's end, and both ends of the circle.
      {7, {2.9, 2.5, 3.0}, 0.2, M_PI, 0.0, roomScan(kTruth)},
      // At a corner of the map: most points off the grid, blocks over its edge.
      {7, {-0.3, 4.2, 2.0}, 0.6, 0.4, 0.0, roomScan(kTruth)},
  };
  const std::vector<Eigen::Vector2d> map = roomMapPoints();
  for (size_t n = 0; n < cases.size(); ++n) {
    SCOPED_TRACE(n);
    const Case& c = cases[n];
    BranchAndBoundSettings settings;
    settings.depth = c.depth;
    const BranchAndBoundMatcher matcher(map, settings);
    Pose2 bnb, exhaustive;
    double bnb_score = -1.0, exhaustive_score = -2.0;
    const bool bnb_found = matcher.match(c.scan, c.center, c.linear_window, c.angular_window,
                                         c.min_score, &bnb, &bnb_score);
    const bool exhaustive_found =
        matcher.matchExhaustive(c.scan, c.center, c.linear_window, c.angular_window, c.min_score,
                                &exhaustive, &exhaustive_score);
    ASSERT_TRUE(exhaustive_found);
    ASSERT_EQ(bnb_found, exhaustive_found);
    EXPECT_EQ(bnb_score, exhaustive_score);
    EXPECT_EQ(bnb.x, exhaustive.x);
    EXPECT_EQ(bnb.y, exhaustive.y);
    EXPECT_EQ(bnb.yaw, exhaustive.yaw);
  }
}

TEST(BranchAndBoundMatcherTest, LeavingTheBestPoseOutGivesTheBestRivalAsAnExhaustiveSearchDoes) {
  const BranchAndBoundMatcher matcher(roomMapPoints());
  const std::vector<Eigen::Vector2d> scan = roomScan(kTruth);
  Pose2 best;
  double best_score = 0.0;
  ASSERT_TRUE(matcher.match(scan, kMapPose, 1.0, 0.6, 0.0, &best, &best_score));
  const ExcludedPoses around_best{best, 0.3, 0.15};
  Pose2 rival, rival_exhaustive;
  double rival_score = 0.0, rival_exhaustive_score = -1.0;
  ASSERT_TRUE(matcher.match(scan, kMapPose, 1.0, 0.6, 0.0, &rival, &rival_score, &around_best));
  ASSERT_TRUE(matcher.matchExhaustive(scan, kMapPose, 1.0, 0.6, 0.0, &rival_exhaustive,
                                      &rival_exhaustive_score, &around_best));
  EXPECT_EQ(rival_score, rival_exhaustive_score);
  EXPECT_EQ(rival.x, rival_exhaustive.x);
  EXPECT_EQ(rival.y, rival_exhaustive.y);
  EXPECT_EQ(rival.yaw, rival_exhaustive.yaw);
  // Outside the excluded poses, and clearly worse: the room has one place that fits.
  EXPECT_TRUE(std::abs(rival.x - best.x) > 0.3 || std::abs(rival.y - best.y) > 0.3 ||
              std::abs(normalizeAngle(rival.yaw - best.yaw)) > 0.15);
  EXPECT_LT(rival_score, best_score - 0.2);
}

TEST(BranchAndBoundMatcherTest, ExcludingTheWholeWindowFindsNothing) {
  const BranchAndBoundMatcher matcher(roomMapPoints());
  const ExcludedPoses everything{kMapPose, 10.0, M_PI};
  Pose2 found;
  EXPECT_FALSE(
      matcher.match(roomScan(kTruth), kMapPose, 1.0, 0.6, 0.0, &found, nullptr, &everything));
}

TEST(BranchAndBoundMatcherTest, EqualsAnExhaustiveSearchAtScatteredWindows) {
  // Mostly windows without the truth: flat fields of near-equal poses on walls, many ties.
  const BranchAndBoundMatcher matcher(roomMapPoints());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(0.3, 5.7), y(0.3, 3.7), yaw(-M_PI, M_PI);
  const double windows[][2] = {{0.3, 0.3}, {0.5, 1.0}, {0.2, M_PI}};
  for (int n = 0; n < 12; ++n) {
    SCOPED_TRACE(n);
    const std::vector<Eigen::Vector2d> scan = roomScan({x(rng), y(rng), yaw(rng)});
    const Pose2 center{x(rng), y(rng), yaw(rng)};
    const double linear = windows[n % 3][0], angular = windows[n % 3][1];
    Pose2 bnb, exhaustive;
    double bnb_score = -1.0, exhaustive_score = -2.0;
    ASSERT_TRUE(matcher.match(scan, center, linear, angular, 0.0, &bnb, &bnb_score));
    ASSERT_TRUE(matcher.matchExhaustive(scan, center, linear, angular, 0.0, &exhaustive,
                                        &exhaustive_score));
    EXPECT_EQ(bnb_score, exhaustive_score);
    EXPECT_EQ(bnb.x, exhaustive.x);
    EXPECT_EQ(bnb.y, exhaustive.y);
    EXPECT_EQ(bnb.yaw, exhaustive.yaw);
    // With the bar at the optimum, every node on the way to it must be kept: one bound below
    // the optimum's score loses it.
    Pose2 barred;
    double barred_score = -3.0;
    ASSERT_TRUE(
        matcher.match(scan, center, linear, angular, exhaustive_score, &barred, &barred_score));
    EXPECT_EQ(barred_score, exhaustive_score);
    EXPECT_EQ(barred.yaw, exhaustive.yaw);
  }
}

TEST(BranchAndBoundMatcherTest, EqualsAnExhaustiveSearchForScansOfAFewPointsOnSharpDots) {
  // The bound has to hold on every node on the way to the optimum, and a scan of many points on
  // walls forgives a bound that is a little short. Here nothing does: dots whose kernel is far
  // narrower than a cell light their own cell only, a scan of one to three points scores one dot
  // per point, many poses tie at the optimum and the first of them (the tie order) must survive;
  // with the bar at the optimum, one bound that misses a cell of a point's sweep shows.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(0.0, 6.0), y(0.0, 4.0), yaw(-M_PI, M_PI);
  std::uniform_real_distribution<double> range(1.0, 4.0);
  std::vector<Eigen::Vector2d> dots;
  for (int n = 0; n < 300; ++n) dots.emplace_back(x(rng), y(rng));
  BranchAndBoundSettings settings;
  settings.sigma = 0.01;
  const BranchAndBoundMatcher matcher(dots, settings);
  const double windows[][2] = {{0.3, 0.5}, {0.6, 0.2}, {0.2, M_PI}, {1.0, 1.0}};
  int mismatches = 0;
  for (int n = 0; n < 200; ++n) {
    std::vector<Eigen::Vector2d> scan;
    for (int p = 0; p < 1 + n % 3; ++p) {
      const double r = range(rng), bearing = yaw(rng);
      scan.emplace_back(r * std::cos(bearing), r * std::sin(bearing));
    }
    const double linear = windows[n % 4][0], angular = windows[n % 4][1];
    const Pose2 center{x(rng), y(rng), yaw(rng)};
    Pose2 exhaustive, bnb;
    double exhaustive_score = -1.0, bnb_score = -2.0;
    ASSERT_TRUE(matcher.matchExhaustive(scan, center, linear, angular, 0.0, &exhaustive,
                                        &exhaustive_score));
    const bool found =
        matcher.match(scan, center, linear, angular, exhaustive_score, &bnb, &bnb_score);
    mismatches += !found || bnb_score != exhaustive_score || bnb.x != exhaustive.x ||
                  bnb.y != exhaustive.y || bnb.yaw != exhaustive.yaw;
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(BranchAndBoundMatcherTest, IsDeterministic) {
  const std::vector<Eigen::Vector2d> map = roomMapPoints();
  const BranchAndBoundMatcher first(map), second(map);
  const std::vector<Eigen::Vector2d> scan = roomScan(kTruth);
  Pose2 a, b, c;
  double score_a = 0.0, score_b = 0.0, score_c = 0.0;
  ASSERT_TRUE(first.match(scan, kMapPose, 2.0, M_PI, 0.5, &a, &score_a));
  ASSERT_TRUE(first.match(scan, kMapPose, 2.0, M_PI, 0.5, &b, &score_b));
  ASSERT_TRUE(second.match(scan, kMapPose, 2.0, M_PI, 0.5, &c, &score_c));
  for (const auto& [pose, score] : {std::pair{b, score_b}, std::pair{c, score_c}}) {
    EXPECT_EQ(pose.x, a.x);
    EXPECT_EQ(pose.y, a.y);
    EXPECT_EQ(pose.yaw, a.yaw);
    EXPECT_EQ(score, score_a);
  }
  EXPECT_EQ(first.level(first.depth() - 1).cells, second.level(second.depth() - 1).cells);
}

TEST(BranchAndBoundMatcherTest, EachLevelHoldsTheMaxOfItsBlockOfLikelihoods) {
  BranchAndBoundSettings settings;
  settings.depth = 5;
  const BranchAndBoundMatcher matcher(roomMapPoints(), settings);
  ASSERT_EQ(matcher.depth(), 5);
  const MaxGrid& likelihood = matcher.level(0);
  EXPECT_GT(*std::max_element(likelihood.cells.begin(), likelihood.cells.end()), 200);
  for (int h = 1; h < matcher.depth(); ++h) {
    SCOPED_TRACE(h);
    const MaxGrid& level = matcher.level(h);
    const int size = 1 << h;
    ASSERT_EQ(level.pad, size - 1);
    ASSERT_EQ(level.width, likelihood.width + level.pad);
    ASSERT_EQ(level.height, likelihood.height + level.pad);
    int mismatches = 0;
    for (int y = -level.pad; y < likelihood.height; ++y) {
      for (int x = -level.pad; x < likelihood.width; ++x) {
        uint8_t block = 0;
        for (int dy = 0; dy < size; ++dy) {
          for (int dx = 0; dx < size; ++dx) block = std::max(block, likelihood.at(x + dx, y + dy));
        }
        mismatches += level.at(x, y) != block;
      }
    }
    EXPECT_EQ(mismatches, 0);
  }
}

TEST(BranchAndBoundMatcherTest, AHugeWindowIsCappedWhereTheScanLeavesTheGrid) {
  expectMatchFindsTruth(1e6);
}

TEST(BranchAndBoundMatcherTest, NonFinitePointsAreLeftOut) {
  const BranchAndBoundMatcher matcher(roomMapPoints());
  const std::vector<Eigen::Vector2d> scan = roomScan(kTruth);
  std::vector<Eigen::Vector2d> dirty = scan;
  dirty.emplace_back(std::numeric_limits<double>::infinity(), 0.0);
  dirty.emplace_back(std::numeric_limits<double>::quiet_NaN(), 1.0);
  Pose2 clean_pose, dirty_pose;
  double clean_score = 0.0, dirty_score = 0.0;
  ASSERT_TRUE(matcher.match(scan, kMapPose, 2.0, M_PI / 3, 0.6, &clean_pose, &clean_score));
  ASSERT_TRUE(matcher.match(dirty, kMapPose, 2.0, M_PI / 3, 0.6, &dirty_pose, &dirty_score));
  EXPECT_EQ(dirty_score, clean_score);
  EXPECT_EQ(dirty_pose.x, clean_pose.x);
  EXPECT_EQ(dirty_pose.y, clean_pose.y);
  EXPECT_EQ(dirty_pose.yaw, clean_pose.yaw);
}

TEST(BranchAndBoundMatcherTest, EmptyMapOrEmptyScanFindsNothing) {
  Pose2 found;
  double score = 0.0;
  const BranchAndBoundMatcher empty(std::vector<Eigen::Vector2d>{});
  EXPECT_FALSE(empty.match(roomScan(kTruth), kMapPose, 1.0, 1.0, 0.0, &found, &score));
  EXPECT_FALSE(empty.matchFullSearch(roomScan(kTruth), 0.0, &found, &score));
  const BranchAndBoundMatcher room(roomMapPoints());
  EXPECT_FALSE(room.match({}, kMapPose, 1.0, 1.0, 0.0, &found, &score));
}

TEST(BranchAndBoundMatcherTest, AngularStepMovesTheFarthestPointByOneCell) {
  // Eq. (7): the chord of the step at the max range is the resolution.
  const double step = angularSearchStep(0.05, 10.0);
  EXPECT_NEAR(2.0 * 10.0 * std::sin(step / 2.0), 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(angularSearchStep(0.05, 0.0), M_PI);
}

}  // namespace
}  // namespace slamsim::core
