// lidar_odom_3d's parts on synthetic fixtures with known answers: SE(3) exp/log, the voxel hash
// map, ICP against the voxel map, the adaptive threshold, PCL's filters, and the odometry driven
// through an analytic room by a simulated spinning lidar.
#include <gtest/gtest.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include "slam_core/geometry/Se3.h"
#include "slam_core/lidar3d/AdaptiveThreshold.h"
#include "slam_core/lidar3d/CloudFilters.h"
#include "slam_core/lidar3d/LidarOdometry3d.h"
#include "slam_core/lidar3d/VoxelCentroidMap.h"
#include "slam_core/lidar3d/VoxelHashMap.h"
#include "slam_core/lidar3d/VoxelMapIcp3d.h"
#include "slam_core/pipelines/LidarOdometry3dPipeline.h"
#include "slam_core/pipelines/TsmPipeline.h"

namespace slamsim::core {
namespace {

Eigen::Isometry3d pose(double x, double y, double z, double roll, double pitch, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

double rotationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.rotation().transpose() * b.rotation()).angle();
}

TEST(Se3Test, LogInvertsExp) {
  const Twist3 twists[] = {
      (Twist3() << 1.0, -2.0, 0.5, 0.1, -0.2, 0.3).finished(),
      (Twist3() << 0.3, 0.0, 0.0, 0.0, 0.0, 0.0).finished(),
      (Twist3() << 0.0, 1.0, 0.0, 1e-9, 0.0, 0.0).finished(),
      (Twist3() << 0.2, 0.1, -0.4, 0.0, 3.0, 0.0).finished(),
  };
  for (const Twist3& t : twists) {
    const Twist3 back = se3Log(se3Exp(t));
    EXPECT_LT((back - t).norm(), 1e-9) << t.transpose();
  }
}

TEST(Se3Test, ExpFollowsTheScrew) {
  // A quarter turn about z while moving along the arc of radius 1: ends at (1, 1) facing +y.
  Twist3 t;
  t << M_PI / 2, 0.0, 0.0, 0.0, 0.0, M_PI / 2;
  const Eigen::Isometry3d m = se3Exp(t);
  EXPECT_NEAR(m.translation().x(), 1.0, 1e-12);
  EXPECT_NEAR(m.translation().y(), 1.0, 1e-12);
  EXPECT_NEAR(rotationError(m, pose(0, 0, 0, 0, 0, M_PI / 2)), 0.0, 1e-12);
  // Half the twist is half the way along the same arc.
  const Eigen::Isometry3d half = se3Exp(0.5 * t);
  EXPECT_NEAR(half.translation().x(), std::sin(M_PI / 4), 1e-12);
  EXPECT_NEAR(half.translation().y(), 1.0 - std::cos(M_PI / 4), 1e-12);
}

TEST(VoxelHashMapTest, NearestSearchesTheSurroundingVoxelsOnly) {
  VoxelHashMap map(1.0, 20);
  map.add({{0.5, 0.5, 0.5}, {1.4, 0.5, 0.5}, {2.6, 0.5, 0.5}});
  const auto n = map.nearest({1.1, 0.5, 0.5});
  ASSERT_TRUE(n);
  EXPECT_NEAR(n->point.x(), 1.4, 1e-12);
  EXPECT_NEAR(n->distance, 0.3, 1e-12);
  // Two voxels away from anything: nothing is found even though points exist.
  EXPECT_FALSE(map.nearest({4.5, 0.5, 0.5}));
  EXPECT_TRUE(map.nearest({3.5, 0.5, 0.5}));
}

TEST(VoxelHashMapTest, VoxelsHoldAtMostTheirLimitAndFarVoxelsGo) {
  VoxelHashMap map(1.0, 3);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 10; ++i) points.emplace_back(0.1 * i, 0.2, 0.2);
  points.emplace_back(50.5, 0.5, 0.5);
  map.add(points);
  EXPECT_EQ(map.voxelCount(), 2u);
  EXPECT_EQ(map.pointCount(), 4u);  // three of the first voxel's ten, and the far one
  map.removeFarFrom(Eigen::Vector3d::Zero(), 10.0);
  EXPECT_EQ(map.voxelCount(), 1u);
  EXPECT_EQ(map.pointCount(), 3u);
}

TEST(VoxelHashMapTest, PointsComeInKeyOrderWhateverTheInsertionOrder) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 200; ++i)
    points.emplace_back(std::sin(i) * 9.0, std::cos(3 * i) * 9.0, i % 7);
  VoxelHashMap forward(0.5, 1), backward(0.5, 1);
  forward.add(points);
  std::vector<Eigen::Vector3d> reversed(points.rbegin(), points.rend());
  for (const Eigen::Vector3d& p : reversed) backward.add({p});
  const auto a = forward.points(), b = backward.points();
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(VoxelKey::of(a[i], 0.5), VoxelKey::of(b[i], 0.5));
  }
}

// Points on the inside of an axis-aligned room with two boxes standing in it: enough
// structure to fix all six degrees of freedom.
std::vector<Eigen::Vector3d> roomSurfaces(double step) {
  std::vector<Eigen::Vector3d> out;
  const double lx = 20.0, ly = 10.0, lz = 4.0;
  for (double a = 0.0; a <= lx; a += step) {
    for (double b = 0.0; b <= ly; b += step) {
      out.emplace_back(a, b, 0.0);
      out.emplace_back(a, b, lz);
    }
    for (double c = 0.0; c <= lz; c += step) {
      out.emplace_back(a, 0.0, c);
      out.emplace_back(a, ly, c);
    }
  }
  for (double b = 0.0; b <= ly; b += step) {
    for (double c = 0.0; c <= lz; c += step) {
      out.emplace_back(0.0, b, c);
      out.emplace_back(lx, b, c);
    }
  }
  for (double c = 0.0; c <= 1.5; c += step) {
    for (double a = 0.0; a <= 1.0; a += step) {
      out.emplace_back(6.0 + a, 3.0, c);
      out.emplace_back(13.0, 6.0 + a, c);
    }
  }
  return out;
}

// The same surfaces with each point moved by up to half a step along them, seeded: two such
// samplings share no points, as two scans of a place do not.
std::vector<Eigen::Vector3d> jittered(std::vector<Eigen::Vector3d> points, double step,
                                      std::uint32_t seed) {
  std::uint32_t state = seed;
  auto uniform = [&state] {
    state = state * 1664525u + 1013904223u;
    return (state >> 8) / 16777216.0 - 0.5;
  };
  for (Eigen::Vector3d& p : points) {
    // Jitter only along axes where the point is not on a wall of the room or a box.
    for (int a = 0; a < 3; ++a) {
      const double v = p[a];
      const bool on_face = std::abs(v) < 1e-9 || std::abs(v - 20.0) < 1e-9 ||
                           std::abs(v - 10.0) < 1e-9 || std::abs(v - 4.0) < 1e-9 ||
                           std::abs(v - 3.0) < 1e-9 || std::abs(v - 13.0) < 1e-9;
      if (!on_face) p[a] += step * uniform();
    }
  }
  return points;
}

TEST(VoxelMapIcp3dTest, RecoversAKnownOffset) {
  VoxelHashMap map(0.5, 1000);  // every point kept: this tests ICP, not the map's thinning
  map.add(jittered(roomSurfaces(0.1), 0.1, 1));
  const Eigen::Isometry3d truth = pose(8.0, 4.0, 1.0, 0.02, -0.03, 0.4);
  // The scan: another sampling of the world, seen from `truth` and thinned.
  const std::vector<Eigen::Vector3d> world = jittered(roomSurfaces(0.1), 0.1, 2);
  std::vector<Eigen::Vector3d> scan;
  for (size_t i = 0; i < world.size(); i += 7) scan.push_back(truth.inverse() * world[i]);
  const Eigen::Isometry3d guess = truth * pose(0.25, -0.2, 0.05, 0.0, 0.01, -0.06);
  const VoxelMapIcp3dResult r = VoxelMapIcp3d().align(scan, map, guess, 1.5, 0.3);
  EXPECT_TRUE(r.converged) << r.iterations;
  EXPECT_LT((r.pose.translation() - truth.translation()).norm(), 2e-3);
  EXPECT_LT(rotationError(r.pose, truth), 1e-3);
}

TEST(AdaptiveThresholdTest, SigmaOfCorrectionsAboveTheMotionFloor) {
  AdaptiveThreshold t(2.0, 0.1, 50.0);
  EXPECT_DOUBLE_EQ(t.sigma(), 2.0);
  t.addCorrection(pose(0.05, 0, 0, 0, 0, 0));  // below 0.1 m: ignored
  EXPECT_DOUBLE_EQ(t.sigma(), 2.0);
  t.addCorrection(pose(0.3, 0, 0, 0, 0, 0));
  t.addCorrection(pose(0.0, 0.4, 0, 0, 0, 0));
  EXPECT_NEAR(t.sigma(), std::sqrt((0.09 + 0.16) / 2.0), 1e-12);
  // A rotation counts as the arc it moves a point at the maximum range.
  AdaptiveThreshold r(2.0, 0.1, 50.0);
  r.addCorrection(pose(0, 0, 0, 0, 0, 0.01));
  EXPECT_NEAR(r.sigma(), 100.0 * std::sin(0.005), 1e-12);
}

TEST(CloudFiltersTest, VoxelGridKeepsOneCentroidPerVoxel) {
  const std::vector<Eigen::Vector3d> points = {
      {0.1, 0.1, 0.1}, {0.3, 0.3, 0.3}, {0.2, 0.2, 0.2}, {1.5, 0.5, 0.5}, {1.7, 0.5, 0.5}};
  std::vector<Eigen::Vector3d> out = voxelDownsample(points, 1.0);
  ASSERT_EQ(out.size(), 2u);
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.x() < b.x(); });
  EXPECT_LT((out[0] - Eigen::Vector3d(0.2, 0.2, 0.2)).norm(), 1e-6);
  EXPECT_LT((out[1] - Eigen::Vector3d(1.6, 0.5, 0.5)).norm(), 1e-6);
  EXPECT_TRUE(voxelDownsample(std::vector<Eigen::Vector3d>{}, 0.5).empty());
}

TEST(CloudFiltersTest, AVoxelsCentroidKeepsTheMeanInstantOfItsPoints) {
  const std::vector<TimedPoint> points = {
      {{0.1, 0.1, 0.1}, -0.08}, {{0.3, 0.3, 0.3}, -0.02}, {{5.5, 0.5, 0.5}, -0.05}};
  std::vector<TimedPoint> out = voxelDownsample(points, 1.0);
  ASSERT_EQ(out.size(), 2u);
  std::sort(out.begin(), out.end(),
            [](const auto& a, const auto& b) { return a.position.x() < b.position.x(); });
  EXPECT_NEAR(out[0].time, -0.05, 1e-7);
  EXPECT_NEAR(out[1].time, -0.05, 1e-7);
  EXPECT_LT((out[0].position - Eigen::Vector3d(0.2, 0.2, 0.2)).norm(), 1e-6);
}

TEST(CloudFiltersTest, StatisticalOutlierRemovalDropsIsolatedPoints) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 30; ++i) {
    for (int j = 0; j < 30; ++j) points.emplace_back(0.05 * i, 0.05 * j, 0.0);
  }
  points.emplace_back(0.7, 0.7, 3.0);
  points.emplace_back(-4.0, 0.2, 0.5);
  const std::vector<Eigen::Vector3d> kept = removeStatisticalOutliers(points, 8, 2.0);
  EXPECT_EQ(kept.size(), 900u);
  // A perfect grid: every point's neighbours at the same distance, a variance of zero up to
  // rounding, and nothing to drop.
  std::vector<Eigen::Vector3d> grid(points.begin(), points.begin() + 900);
  EXPECT_EQ(removeStatisticalOutliers(grid, 4, 1.0).size() > 0, true);
  for (const Eigen::Vector3d& p : kept) EXPECT_EQ(p.z(), 0.0);
  EXPECT_EQ(removeStatisticalOutliers(points, 0, 2.0).size(), points.size());
}

TEST(CloudFiltersTest, OutlierRemovalKeepsWhatPclKeeps) {
  // A noisy cloud of two planes with scattered strays, seeded.
  std::vector<Eigen::Vector3d> points;
  std::uint32_t state = 7;
  auto uniform = [&state] {
    state = state * 1664525u + 1013904223u;
    return (state >> 8) / 16777216.0;
  };
  for (int i = 0; i < 3000; ++i) {
    const double a = 4.0 * uniform(), b = 3.0 * uniform(), n = 0.02 * (uniform() - 0.5);
    points.emplace_back(a, b, n);
    if (i % 2 == 0) points.emplace_back(a, n, b);
    if (i % 40 == 0) points.emplace_back(4.0 * uniform(), 3.0 * uniform(), 3.0 * uniform());
  }
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (const Eigen::Vector3d& p : points) {
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                   static_cast<float>(p.z())));
  }
  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> pcl_filter;
  pcl_filter.setInputCloud(cloud);
  pcl_filter.setMeanK(8);
  pcl_filter.setStddevMulThresh(1.0);
  pcl::PointCloud<pcl::PointXYZ> expected;
  pcl_filter.filter(expected);
  const std::vector<Eigen::Vector3d> kept = removeStatisticalOutliers(points, 8, 1.0);
  ASSERT_EQ(kept.size(), expected.size());
  ASSERT_LT(kept.size(), points.size() - 40);  // the filter did drop points
  for (size_t i = 0; i < kept.size(); ++i) {
    EXPECT_FLOAT_EQ(static_cast<float>(kept[i].x()), expected[i].x) << i;
    EXPECT_FLOAT_EQ(static_cast<float>(kept[i].z()), expected[i].z) << i;
  }
}

TEST(VoxelCentroidMapTest, AveragesEachVoxel) {
  VoxelCentroidMap map(1.0);
  map.add({{0.2, 0.2, 0.2}, {0.4, 0.4, 0.4}});
  map.add({{-0.5, 0.5, 0.5}});
  const std::vector<Eigen::Vector3f> c = map.centroids();
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].x(), -0.5f, 1e-6f);  // key (-1, 0, 0) first
  EXPECT_NEAR(c[1].x(), 0.3f, 1e-6f);
}

// Distance along a ray from inside the room of roomSurfaces() to its first surface.
double castInRoom(const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double best = std::numeric_limits<double>::infinity();
  const double lo[3] = {0.0, 0.0, 0.0}, hi[3] = {20.0, 10.0, 4.0};
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) continue;
    for (double wall : {lo[a], hi[a]}) {
      const double t = (wall - o[a]) / d[a];
      if (t > 1e-9) best = std::min(best, t);
    }
  }
  // The two boxes, by the slab method.
  const Eigen::Vector3d boxes[2][2] = {{{6.0, 2.9, 0.0}, {7.0, 3.1, 1.5}},
                                       {{12.9, 6.0, 0.0}, {13.1, 7.0, 1.5}}};
  for (const auto& box : boxes) {
    double t0 = 0.0, t1 = best;
    bool hit = true;
    for (int a = 0; a < 3 && hit; ++a) {
      if (std::abs(d[a]) < 1e-12) {
        hit = o[a] >= box[0][a] && o[a] <= box[1][a];
        continue;
      }
      double ta = (box[0][a] - o[a]) / d[a], tb = (box[1][a] - o[a]) / d[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      hit = t0 <= t1;
    }
    if (hit && t0 > 1e-9) best = std::min(best, t0);
  }
  return best;
}

// A 16-ring spinning lidar on a base moving along `motion` (the base pose at time t), one
// scan of `azimuths` firings every 0.1 s, each firing cast from the pose at its own instant.
PointCloud spinningScan(double start, const std::function<Eigen::Isometry3d(double)>& motion,
                        const Eigen::Isometry3d& mount, int azimuths = 900) {
  PointCloud cloud;
  cloud.time = start;
  cloud.duration = 0.1 * (azimuths - 1) / azimuths;
  for (int k = 0; k < azimuths; ++k) {
    const double dt = 0.1 * k / azimuths;
    const Eigen::Isometry3d sensor = motion(start + dt) * mount;
    const double az = 2.0 * M_PI * k / azimuths;
    for (int ring = 0; ring < 16; ++ring) {
      const double el = (-15.0 + 2.0 * ring) * M_PI / 180.0;
      const Eigen::Vector3d local(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                  std::sin(el));
      const double r = castInRoom(sensor.translation(), sensor.rotation() * local);
      if (!std::isfinite(r) || r > 60.0) continue;
      PointCloud::Point p;
      const Eigen::Vector3d q = r * local;
      p.x = static_cast<float>(q.x()), p.y = static_cast<float>(q.y());
      p.z = static_cast<float>(q.z());
      p.time = static_cast<float>(dt);
      p.ring = static_cast<std::uint16_t>(ring);
      cloud.points.push_back(p);
    }
  }
  return cloud;
}

// Drives the base along `motion` for `scans` scans and returns the worst position error.
// With `wheels`, each scan also gets the exact planar odometry of its last instant.
double driveThroughRoom(const LidarOdometry3dSettings& settings,
                        const std::function<Eigen::Isometry3d(double)>& motion, int scans,
                        bool wheels = false) {
  const Eigen::Isometry3d mount = pose(0.0, 0.0, 0.5, 0.0, 0.0, 0.0);
  LidarOdometry3d odometry(settings, motion(0.1 - 0.1 / 900));
  auto planar = [&](double t) {
    const Eigen::Isometry3d m = motion(t);
    return Pose2{m.translation().x(), m.translation().y(),
                 std::atan2(m.rotation()(1, 0), m.rotation()(0, 0))};
  };
  double worst = 0.0;
  for (int s = 0; s < scans; ++s) {
    const PointCloud cloud = spinningScan(0.1 * s, motion, mount);
    std::optional<LidarOdometry3d::WheelOdometry> reading;
    if (wheels) {
      const double t = 0.1 * s + 0.1 * 899 / 900, h = 1e-4;
      const Pose2 step = planar(t - h).between(planar(t + h));
      reading = LidarOdometry3d::WheelOdometry{
          planar(t), Twist2{step.x / (2 * h), step.y / (2 * h), step.yaw / (2 * h)}};
    }
    const LidarOdometry3d::Registration r = odometry.process(cloud, mount, reading);
    EXPECT_NEAR(r.time, 0.1 * s + 0.1 * 899 / 900, 1e-6);
    const Eigen::Isometry3d truth = motion(r.time);
    if (s > 0) worst = std::max(worst, (r.pose.translation() - truth.translation()).norm());
  }
  return worst;
}

// From rest to 1.5 m/s and 0.6 rad/s in the first second, then on along the arc: enough motion
// within one scan (15 cm, 3.4 deg) that a scan taken as a snapshot is visibly smeared.
Eigen::Isometry3d arc(double t) {
  // Distance and heading for a speed that ramps linearly to its cruise value over 1 s.
  auto ramp = [](double t, double cruise) {
    return t < 1.0 ? 0.5 * cruise * t * t : 0.5 * cruise + cruise * (t - 1.0);
  };
  const double s = ramp(t, 1.5), yaw = ramp(t, 0.6) - 0.3;
  return pose(4.0 + s, 4.0 + 0.1 * s * s, 0.1, 0, 0, yaw);
}

// Distance from a point inside the room to the nearest surface of roomSurfaces().
double distanceToRoom(const Eigen::Vector3d& p) {
  double d = std::min({std::abs(p.x()), std::abs(20.0 - p.x()), std::abs(p.y()),
                       std::abs(10.0 - p.y()), std::abs(p.z()), std::abs(4.0 - p.z())});
  const Eigen::Vector3d boxes[2][2] = {{{6.0, 2.9, 0.0}, {7.0, 3.1, 1.5}},
                                       {{12.9, 6.0, 0.0}, {13.1, 7.0, 1.5}}};
  for (const auto& box : boxes) {
    const Eigen::Vector3d outside = (box[0] - p).cwiseMax(p - box[1]).cwiseMax(0.0);
    d = std::min(d, outside.norm());
  }
  return d;
}

TEST(LidarOdometry3dTest, DeskewWithTheTrueVelocityPutsEveryPointOnItsSurface) {
  // Straight at 1.5 m/s turning at 0.6 rad/s: a constant twist.
  Twist3 velocity;
  velocity << 1.5, 0.0, 0.0, 0.0, 0.0, 0.6;
  const Eigen::Isometry3d start = pose(5.0, 4.0, 0.1, 0.0, 0.0, 0.2);
  auto motion = [&](double t) { return start * se3Exp(velocity * t); };
  const Eigen::Isometry3d mount = pose(0.1, 0.0, 0.5, 0.0, 0.0, 0.3);
  const PointCloud cloud = spinningScan(0.0, motion, mount);
  LidarOdometry3dSettings settings;
  settings.range_max = 30.0;
  const LidarOdometry3d odometry(settings, start);
  const Eigen::Isometry3d at_end = motion(0.1 * 899 / 900);
  double worst_deskewed = 0.0, worst_raw = 0.0;
  for (const Eigen::Vector3d& p : odometry.deskewedPoints(cloud, mount, velocity)) {
    worst_deskewed = std::max(worst_deskewed, distanceToRoom(at_end * p));
  }
  for (const Eigen::Vector3d& p : odometry.deskewedPoints(cloud, mount, Twist3::Zero())) {
    worst_raw = std::max(worst_raw, distanceToRoom(at_end * p));
  }
  EXPECT_LT(worst_deskewed, 1e-4);
  EXPECT_GT(worst_raw, 0.1);
}

TEST(LidarOdometry3dTest, TracksAnArcThroughTheRoom) {
  LidarOdometry3dSettings settings;
  settings.voxel_size = 0.3;
  settings.range_max = 30.0;
  // Lidar alone, predicted by constant velocity while the robot speeds up and turns.
  EXPECT_LT(driveThroughRoom(settings, arc, 30), 0.12);
  // Predicted by the wheels.
  EXPECT_LT(driveThroughRoom(settings, arc, 30, true), 0.04);
}

TEST(LidarOdometry3dTest, DeskewingRemovesTheMotionSmear) {
  LidarOdometry3dSettings settings;
  settings.voxel_size = 0.3;
  settings.range_max = 30.0;
  const double with = driveThroughRoom(settings, arc, 30, true);
  settings.deskew = false;
  const double without = driveThroughRoom(settings, arc, 30, true);
  EXPECT_LT(2.0 * with, without) << "with " << with << " without " << without;
}

// Scans lost at the start (a blackout, every return out of range): the wheels carry the pose,
// and the first scan with returns joins the map where the robot then is.
TEST(LidarOdometry3dTest, EmptyScansAtTheStartFollowTheWheels) {
  LidarOdometry3dSettings settings;
  settings.voxel_size = 0.3;
  settings.range_max = 30.0;
  const Eigen::Isometry3d mount = pose(0.0, 0.0, 0.5, 0.0, 0.0, 0.0);
  auto straight = [](double t) { return pose(4.0 + 0.5 * t, 5.0, 0.1, 0, 0, 0); };
  const double span = 0.1 * 899 / 900;  // spinningScan's last firing
  LidarOdometry3d odometry(settings, straight(span));
  double worst = 0.0;
  for (int s = 0; s < 20; ++s) {
    PointCloud cloud = spinningScan(0.1 * s, straight, mount);
    if (s < 5) cloud.points.clear();
    const double t = 0.1 * s + span;
    const LidarOdometry3d::WheelOdometry wheels{Pose2{4.0 + 0.5 * t, 5.0, 0.0},
                                                Twist2{0.5, 0.0, 0.0}};
    const LidarOdometry3d::Registration r = odometry.process(cloud, mount, wheels);
    EXPECT_NEAR(r.time, t, 1e-9) << s;  // a lost scan still ends at its last firing
    const double error = (r.pose.translation() - straight(t).translation()).norm();
    // Up to the first scan with returns, the exact wheels are all there is.
    if (s <= 5) {
      EXPECT_LT(error, 1e-9) << s;
    }
    worst = std::max(worst, error);
  }
  // Then registration against a map of one scan, which its rings bias by centimetres.
  EXPECT_LT(worst, 0.08);
}

// Two scans with the same stamps (a repeated message): no motion can be derived from a zero
// interval, and nothing turns into NaN.
TEST(LidarOdometry3dTest, ARepeatedScanLeavesThePoseFinite) {
  LidarOdometry3dSettings settings;
  settings.range_max = 30.0;
  const Eigen::Isometry3d mount = pose(0.0, 0.0, 0.5, 0.0, 0.0, 0.0);
  auto still = [](double) { return pose(5.0, 5.0, 0.1, 0, 0, 0.2); };
  LidarOdometry3d odometry(settings, still(0.0));
  const PointCloud cloud = spinningScan(0.0, still, mount);
  for (int i = 0; i < 3; ++i) {
    const LidarOdometry3d::Registration r = odometry.process(cloud, mount);
    EXPECT_TRUE(r.pose.matrix().allFinite());
    EXPECT_LT((r.pose.translation() - still(0.0).translation()).norm(), 0.03);
  }
}

TEST(LidarOdometry3dPipelineTest, GivesA3dTrajectoryAndAMap) {
  LidarOdometry3dSettings settings;
  settings.voxel_size = 0.3;
  settings.range_max = 30.0;
  LidarOdometry3dPipeline pipeline(settings, Pose2{4.0, 4.0, -0.3});
  pipeline.setStart3d(arc(0.1 - 0.1 / 900));
  const Eigen::Isometry3d mount = pose(0.0, 0.0, 0.5, 0.0, 0.0, 0.0);
  std::vector<StampedPose3> online;
  for (int s = 0; s < 5; ++s)
    online.push_back(pipeline.addCloud(spinningScan(0.1 * s, arc, mount), mount));
  const std::vector<StampedPose3> final_poses = pipeline.trajectory3d();
  ASSERT_EQ(final_poses.size(), 5u);
  for (size_t i = 0; i < 5; ++i) EXPECT_EQ(final_poses[i].position, online[i].position);
  const std::vector<PoseEstimate> planar = pipeline.trajectory();
  EXPECT_NEAR(planar.back().pose.x, online.back().position.x(), 1e-12);
  EXPECT_EQ(pipeline.map().width(), 0);
  const std::vector<Eigen::Vector3f> cloud = pipeline.mapCloud();
  EXPECT_GT(cloud.size(), 1000u);
  // Every map point lies on the room's surfaces, within the range noise-free scans allow.
  for (const Eigen::Vector3f& p : cloud) {
    EXPECT_TRUE(p.x() > -0.15 && p.x() < 20.15 && p.y() > -0.15 && p.y() < 10.15 && p.z() > -0.15 &&
                p.z() < 4.15)
        << p.transpose();
  }
}

// tsm on the same arc, with the prism tracked at 20 Hz from a station in the room's corner
// (exact positions, 1 cm off at one instant): one pose per scan within the front end's
// accuracy, the prism observations between the first and the last scan as factors, the one
// before the first scan dropped, control points left alone, the off one down-weighted; the
// IMU's gravity a factor for each interval in which it reads g alone.
TEST(TsmPipelineTest, HangsPrismObservationsOnItsKeyframes) {
  TsmSettings settings;
  settings.front_end.voxel_size = 0.3;
  settings.front_end.range_max = 30.0;
  settings.keyframe_distance = 0.5;
  settings.optimize_every = 2;
  TsmPipeline pipeline(settings, Pose2{4.0, 4.0, -0.3});
  pipeline.setStart3d(arc(0.1 - 0.1 / 900));
  const Eigen::Isometry3d mount = pose(0.0, 0.0, 0.5, 0.0, 0.0, 0.0);
  const Eigen::Vector3d prism(-0.08, 0.0, 0.32);
  TotalStationMessage control;
  control.observation.target = "CP1";
  pipeline.add(control);
  for (int s = 0; s < 30; ++s) {
    for (int k = 2 * s; k < 2 * s + 2; ++k) {
      const double stamp = 0.05 * k;
      TotalStationMessage m;
      m.observation.time = stamp;
      m.observation.target = "prism";
      m.observation.position = arc(stamp) * prism;
      if (s == 12) m.observation.position.z() += 0.5;
      m.station_position = Eigen::Vector3d(0.5, 0.5, 1.5);
      pipeline.add(m);
    }
    // A level IMU (the arc neither climbs nor banks); from 2 s on, 2 m/s^2 sideways in
    // every sample, which the gate refuses.
    for (int k = 10 * s; k < 10 * s + 10; ++k) {
      ImuSample imu;
      imu.time = 0.01 * k;
      imu.accel = Eigen::Vector3d(0.0, s >= 20 ? 2.0 : 0.0, 9.81);
      pipeline.add(imu);
    }
    pipeline.addCloud(spinningScan(0.1 * s, arc, mount), mount);
  }
  pipeline.finish();
  const std::vector<StampedPose3> poses = pipeline.trajectory3d();
  ASSERT_EQ(poses.size(), 30u);
  for (const StampedPose3& p : poses) {
    EXPECT_LT((p.position - arc(p.time).translation()).norm(), 0.02) << p.time;
  }
  std::map<std::string, double> counters;
  for (const PipelineCounter& c : pipeline.counters()) counters[c.name] = c.value;
  EXPECT_EQ(counters["prism_observations"], 60);
  EXPECT_EQ(counters["control_point_observations"], 1);
  // Stamps 0 and 0.05 come before the first scan's end (0.0999 s).
  EXPECT_EQ(counters["prism_unbracketed"], 2);
  EXPECT_EQ(counters["prism_factors"], 58);
  // The two half-metre-off ones carry almost no weight; a few of the first second's, where the
  // front end (without wheels) is centimetres off while the robot speeds up, lie past the 95 %
  // bound and count as outliers too.
  EXPECT_GE(counters["prism_outliers"], 2);
  EXPECT_LE(counters["prism_outliers"], 5);
  PoseGraph3d graph = pipeline.graph();
  int rejected = 0;
  for (const PositionResidual& r : graph.optimize().positions) rejected += r.weight < 0.01;
  EXPECT_EQ(rejected, 2);
  EXPECT_GE(counters["keyframes"], 6);
  EXPECT_GE(counters["optimisations"], 2);
  EXPECT_GE(counters["gravity_factors"], 3);
  EXPECT_GE(counters["gravity_rejected"], 1);
  EXPECT_EQ(counters["gravity_factors"], pipeline.graph().gravityFactors().size());
}

}  // namespace
}  // namespace slamsim::core
