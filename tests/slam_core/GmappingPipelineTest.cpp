// The gmapping pipeline driven around a lap of the synthetic room: the path and map it
// reports, its particle log and snapshots, and how it corrects drifting odometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "SyntheticRoom.h"
#include "slam_core/io/PngImage.h"
#include "slam_core/pipelines/GmappingPipeline.h"

namespace slamsim::core {
namespace {

// The room's walls lie on multiples of 5 cm, exactly on cell borders, where rounding splits a
// wall's hits between two rows of cells; the pipeline's map frame is the room's moved by a
// fraction of a cell (its origin is the start pose in that frame), so the walls lie inside
// cells as real walls do.
const Pose2 kMapFrame{0.013, 0.027, 0.0};

// One lap of a 1 m circle in the room, one scan every 5 cm (a 0.049995 m chord).
Pose2 circlePose(int i) {
  const double a = 0.05 * i;
  return {2.0 + std::cos(a), 2.0 + std::sin(a), normalizeAngle(a + M_PI / 2)};
}
constexpr int kScans = 126;
constexpr int kParticles = 10;

// linearUpdate 0.09 m: two chords (0.09999 m) reach it, one does not, so every second scan
// is processed (a threshold of exactly 0.1 would need three).
GmappingSettings lapSettings() {
  GmappingSettings s;
  s.filter.particles = kParticles;
  s.linear_update = 0.09;
  return s;
}
constexpr int kProcessed = 1 + (kScans - 1) / 2;

struct LapDrive {
  std::unique_ptr<GmappingPipeline> pipeline;
  std::vector<Pose2> truth;     // in the map frame
  std::vector<Pose2> odometry;  // in the odometry frame, which starts at the room pose
  std::vector<PoseEstimate> online;
};

// The odometry integrates each true step after `distort` (the identity: exact odometry).
LapDrive drive(const GmappingSettings& settings,
               const std::function<Pose2(const Pose2&)>& distort = nullptr) {
  LapDrive run;
  run.pipeline = std::make_unique<GmappingPipeline>(settings, kMapFrame.compose(circlePose(0)), 17);
  Pose2 odometry = circlePose(0);
  for (int i = 0; i < kScans; ++i) {
    const Pose2 pose = circlePose(i);
    if (i > 0) {
      const Pose2 step = circlePose(i - 1).between(pose);
      odometry = odometry.compose(distort ? distort(step) : step);
    }
    run.truth.push_back(kMapFrame.compose(pose));
    run.odometry.push_back(odometry);
    run.pipeline->add(OdometryReading{0.1 * i, odometry, std::nullopt});
    LidarScan scan = test::roomScanAt(pose);
    scan.time = 0.1 * i;
    run.online.push_back(run.pipeline->addScan(scan, {}));
  }
  run.pipeline->finish();
  return run;
}

// Driven once, read by several tests.
const LapDrive& exactLap() {
  static const LapDrive run = drive(lapSettings());
  return run;
}

double headingError(const Pose2& a, const Pose2& b) {
  return std::abs(normalizeAngle(a.yaw - b.yaw));
}

std::map<std::string, double> countersOf(const SlamPipeline& pipeline) {
  std::map<std::string, double> out;
  for (const PipelineCounter& c : pipeline.counters()) out[c.name] = c.value;
  return out;
}

// Distance from a point of the map frame to the nearest wall of SyntheticRoom.h's room (and its
// box).
double distanceToRoomWalls(double map_x, double map_y) {
  const double x = map_x - kMapFrame.x, y = map_y - kMapFrame.y;
  const double walls[][4] = {{0, 0, 6, 0}, {6, 0, 6, 4},   {6, 4, 0, 4},     {0, 4, 0, 0},
                             {4, 1, 5, 1}, {5, 1, 5, 1.5}, {5, 1.5, 4, 1.5}, {4, 1.5, 4, 1}};
  double best = 1e9;
  for (const auto& w : walls) {
    const double ex = w[2] - w[0], ey = w[3] - w[1];
    const double t =
        std::clamp(((x - w[0]) * ex + (y - w[1]) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    best = std::min(best, std::hypot(x - (w[0] + t * ex), y - (w[1] + t * ey)));
  }
  return best;
}

TEST(GmappingPipelineTest, TrajectoryHasAPosePerScanOnTheTruePath) {
  const LapDrive& run = exactLap();
  const std::vector<PoseEstimate> t = run.pipeline->trajectory();
  ASSERT_EQ(t.size(), static_cast<size_t>(kScans));
  for (int i = 0; i < kScans; ++i) {
    EXPECT_DOUBLE_EQ(t[i].time, 0.1 * i);
    EXPECT_LT(t[i].pose.distanceTo(run.truth[i]), 0.05) << i;
    EXPECT_LT(headingError(t[i].pose, run.truth[i]), 0.02) << i;
  }
  EXPECT_LT(t.back().pose.distanceTo(run.truth.back()), 0.04);
}

TEST(GmappingPipelineTest, OnlinePosesFollowTheTruePath) {
  const LapDrive& run = exactLap();
  ASSERT_EQ(run.online.size(), static_cast<size_t>(kScans));
  EXPECT_EQ(run.online[0].pose.x, run.truth[0].x);  // the first scan is at the origin
  for (int i = 0; i < kScans; ++i) {
    EXPECT_DOUBLE_EQ(run.online[i].time, 0.1 * i);
    EXPECT_LT(run.online[i].pose.distanceTo(run.truth[i]), 0.05) << i;
  }
}

// The best particle's map: walls where the room has them, and free space inside.
TEST(GmappingPipelineTest, MapHasTheRoomsWalls) {
  const OccupancyRaster map = exactLap().pipeline->map();
  ASSERT_GT(map.width(), 0);
  ASSERT_GT(map.height(), 0);
  size_t occupied = 0, near_wall = 0, free = 0;
  for (int row = 0; row < map.height(); ++row) {
    for (int col = 0; col < map.width(); ++col) {
      const OccupancyRaster::Cell c = map.at(col, row);
      if (c == OccupancyRaster::Cell::kFree) ++free;
      if (c != OccupancyRaster::Cell::kOccupied) continue;
      ++occupied;
      near_wall += distanceToRoomWalls(map.cellCenterX(col), map.cellCenterY(row)) < 0.08;
    }
  }
  // The room's perimeter is 20 m plus the box's 3 m: ~460 cells of 5 cm, most of them seen.
  EXPECT_GT(occupied, 300u);
  EXPECT_GT(static_cast<double>(near_wall), 0.97 * occupied);
  EXPECT_GT(free, 5000u);                                              // of the ~9600 cells inside
  EXPECT_EQ(map.atPoint(2.013, 2.027), OccupancyRaster::Cell::kFree);  // the circle's centre
  EXPECT_EQ(map.atPoint(3.513, 3.027), OccupancyRaster::Cell::kFree);
  EXPECT_EQ(map.atPoint(7.0, 2.0), OccupancyRaster::Cell::kUnknown);  // outside the room
}

TEST(GmappingPipelineTest, FilesHoldTheParticleLogAndSnapshots) {
  const LapDrive& run = exactLap();
  const std::vector<PipelineFile> files = run.pipeline->files();
  std::map<std::string, std::string> by_name;
  for (const PipelineFile& f : files) by_name[f.name] = f.content;
  ASSERT_EQ(by_name.count("particles.csv"), 1u);
  ASSERT_EQ(by_name.count("particles_initial.png"), 1u);
  ASSERT_EQ(by_name.count("particles_final.png"), 1u);
  EXPECT_EQ(files.front().name, "particles.csv");
  EXPECT_EQ(files.back().name, "particles_final.png");

  // A header, then one row per processed scan.
  std::istringstream csv(by_name["particles.csv"]);
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("time_s,particles,effective,", 0), 0u) << line;
  std::vector<std::string> rows;
  while (std::getline(csv, line)) rows.push_back(line);
  const std::map<std::string, double> counters = countersOf(*run.pipeline);
  EXPECT_EQ(rows.size(), static_cast<size_t>(counters.at("updates")));
  EXPECT_EQ(rows.size(), static_cast<size_t>(kProcessed));
  // Processed scans are every second one: times 0, 0.2, 0.4, ...
  EXPECT_EQ(rows[0].rfind("0.000000,10,", 0), 0u) << rows[0];
  EXPECT_EQ(rows[1].rfind("0.200000,10,", 0), 0u) << rows[1];
  EXPECT_EQ(rows.back().rfind("12.400000,10,", 0), 0u) << rows.back();

  for (const char* name : {"particles_initial.png", "particles_final.png"}) {
    const DecodedPng png = decodePng(by_name[name]);
    EXPECT_EQ(png.channels, 3) << name;
    EXPECT_GE(png.width, 400) << name;
  }
}

TEST(GmappingPipelineTest, CountersDescribeTheRun) {
  const LapDrive& run = exactLap();
  const std::map<std::string, double> c = countersOf(*run.pipeline);
  for (const char* name :
       {"updates", "resamplings", "kld_resamplings", "particles_mean", "particles_final",
        "effective_mean", "failed_matches", "map_memory_peak_mb", "converged"}) {
    EXPECT_EQ(c.count(name), 1u) << name;
  }
  EXPECT_EQ(c.at("updates"), kProcessed);
  EXPECT_DOUBLE_EQ(c.at("particles_mean"), kParticles);  // selective: the count never changes
  EXPECT_EQ(c.at("particles_final"), kParticles);
  EXPECT_EQ(c.at("kld_resamplings"), 0.0);
  EXPECT_LE(c.at("resamplings"), kProcessed - 1.0);
  EXPECT_GT(c.at("effective_mean"), 0.0);
  EXPECT_LE(c.at("effective_mean"), kParticles);
  EXPECT_EQ(c.at("failed_matches"), 0.0);
  EXPECT_GT(c.at("map_memory_peak_mb"), 0.0);
  // Exact odometry and no prior spread: the cloud stays within 3 cm / 0.02 rad from the start.
  EXPECT_EQ(c.at("converged"), 1.0);
  ASSERT_EQ(c.count("convergence_time_s"), 1u);
  EXPECT_EQ(c.at("convergence_time_s"), 0.0);
}

// Odometry 8% long and turning 5% too much: after a lap it is tens of centimetres off, the
// filter's path stays within centimetres of the truth.
TEST(GmappingPipelineTest, CorrectsDriftingOdometry) {
  const LapDrive run = drive(lapSettings(), [](const Pose2& step) {
    return Pose2{1.08 * step.x, 1.08 * step.y, 1.05 * step.yaw};
  });
  const std::vector<PoseEstimate> t = run.pipeline->trajectory();
  ASSERT_EQ(t.size(), static_cast<size_t>(kScans));
  double worst_odometry = 0.0, worst_estimate = 0.0;
  for (int i = 0; i < kScans; ++i) {
    // The odometry frame starts at the room pose, the map frame at kMapFrame of it.
    worst_odometry = std::max(worst_odometry, run.odometry[i].distanceTo(circlePose(i)));
    worst_estimate = std::max(worst_estimate, t[i].pose.distanceTo(run.truth[i]));
  }
  ASSERT_GT(worst_odometry, 0.3);  // the drift is real
  EXPECT_LT(worst_estimate, 0.08);
  EXPECT_LT(worst_estimate, 0.2 * worst_odometry);
  EXPECT_LT(t.back().pose.distanceTo(run.truth.back()), 0.04);
  EXPECT_LT(headingError(t.back().pose, run.truth.back()), 0.03);
}

// online_pose: weighted_mean starts at the mean of the particles drawn around the start, and
// changes the online poses only: the path and the map follow the best particle as before.
TEST(GmappingPipelineTest, WeightedMeanOnlinePoseChangesOnlyTheOnlinePoses) {
  GmappingSettings best = lapSettings();
  best.filter.initial_sigma_xy = 0.02;
  best.filter.initial_sigma_theta = 0.01;
  GmappingSettings mean = best;
  mean.online_pose = OnlinePose::kWeightedMean;
  const LapDrive a = drive(best);
  const LapDrive b = drive(mean);

  // After the first scan the weights are equal: the mean of the drawn poses. The first online
  // pose of `best` is one of them (all equal weight: the first particle).
  GmappingPipeline first(mean, kMapFrame.compose(circlePose(0)), 17);
  first.add(OdometryReading{0.0, circlePose(0), std::nullopt});
  LidarScan scan = test::roomScanAt(circlePose(0));
  scan.time = 0.0;
  const Pose2 online = first.addScan(scan, {}).pose;
  const std::vector<Pose2> drawn = first.particlePoses();
  const std::vector<double> equal(drawn.size(), 1.0 / static_cast<double>(drawn.size()));
  const Pose2 expected = weightedMeanPose(drawn, equal);
  EXPECT_NEAR(online.x, expected.x, 1e-12);
  EXPECT_NEAR(online.y, expected.y, 1e-12);
  EXPECT_NEAR(online.yaw, expected.yaw, 1e-12);
  EXPECT_GT(online.distanceTo(drawn.front()), 1e-4);  // the cloud has spread: not one particle
  EXPECT_EQ(a.online[0].pose.x, drawn.front().x);

  size_t differing = 0;
  for (int i = 0; i < kScans; ++i) {
    EXPECT_LT(b.online[i].pose.distanceTo(b.truth[i]), 0.05) << i;
    if (b.online[i].pose.distanceTo(a.online[i].pose) > 1e-9) ++differing;
  }
  EXPECT_GT(differing, static_cast<size_t>(kScans / 2));
  const std::vector<PoseEstimate> ta = a.pipeline->trajectory(), tb = b.pipeline->trajectory();
  ASSERT_EQ(ta.size(), tb.size());
  for (size_t i = 0; i < ta.size(); ++i) {
    EXPECT_EQ(ta[i].pose.x, tb[i].pose.x) << i;
    EXPECT_EQ(ta[i].pose.y, tb[i].pose.y) << i;
    EXPECT_EQ(ta[i].pose.yaw, tb[i].pose.yaw) << i;
  }
  EXPECT_TRUE(a.pipeline->map() == b.pipeline->map());
}

// gmapping_improved's alternating schedule on the same lap: KLD steps run and shrink the cloud,
// which stays on the true path.
TEST(GmappingPipelineTest, KldSchemeAdaptsTheParticleCount) {
  GmappingSettings s = lapSettings();
  s.filter.particles = 20;
  s.filter.scheme = ResamplingScheme::kAlternatingKld;
  s.filter.kld.min_particles = 5;
  s.filter.kld.max_particles = 20;
  const LapDrive run = drive(s);
  const std::map<std::string, double> c = countersOf(*run.pipeline);
  // Updates 2, 4, ... are KLD steps.
  EXPECT_EQ(c.at("kld_resamplings"), (kProcessed - 1) / 2);
  EXPECT_LT(c.at("particles_mean"), 20.0);
  EXPECT_GE(c.at("particles_final"), 5.0);
  const std::vector<PoseEstimate> t = run.pipeline->trajectory();
  for (int i = 0; i < kScans; ++i) EXPECT_LT(t[i].pose.distanceTo(run.truth[i]), 0.05) << i;
}

}  // namespace
}  // namespace slamsim::core
