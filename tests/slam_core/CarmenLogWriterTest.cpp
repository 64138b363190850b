#include <gtest/gtest.h>

#include <sstream>
#include <vector>

#include "slam_core/io/CarmenLogReader.h"
#include "slam_core/io/CarmenLogWriter.h"

namespace slamsim::core {
namespace {

struct Recorded {
  std::vector<std::string> lines;
  std::string text() const {
    std::string all;
    for (const std::string& l : lines) all += l;
    return all;
  }
};

LidarScan scanAt(double time, int beams = 5) {
  LidarScan scan;
  scan.time = time;
  scan.angle_min = -1.0;
  scan.angle_increment = 0.5;
  scan.range_max = 8.0;
  scan.ranges.assign(beams, 2.0);
  scan.ranges[1] = LidarScan::kNoReturn;
  for (int i = 0; i < beams; ++i) scan.beam_time.push_back(0.01 * i);
  return scan;
}

double stampOf(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> tokens;
  for (std::string t; in >> t;) tokens.push_back(t);
  return std::stod(tokens[tokens.size() - 3]);
}

// The harness order: ODOM readings every 20 ms, a scan stamped at 0.05 s reported when its last
// beam is done (after the ODOM readings of 0.06 and 0.08 s). The file comes out in time order.
TEST(CarmenLogWriterTest, WritesLinesInTimeOrder) {
  Recorded out;
  CarmenLogWriter writer([&](const std::string& l) { out.lines.push_back(l); }, 0.1,
                         Pose2{0.2, 0.0, 0.0});
  for (int i = 0; i <= 4; ++i) writer.odometry(0.02 * i, {0.01 * i, 0.0, 0.0}, {0.5, 0.0, 0.0});
  writer.laser(scanAt(0.05), {0.2, 0.0, 0.0}, {1.0, 2.0, 0.0});
  for (int i = 5; i <= 20; ++i) writer.odometry(0.02 * i, {0.01 * i, 0.0, 0.0}, {0.5, 0.0, 0.0});
  writer.flush();
  ASSERT_EQ(out.lines.size(), 3u + 21u + 2u);
  EXPECT_EQ(out.lines[0].rfind("PARAM robot_frontlaser_offset 0.200000", 0), 0u);
  EXPECT_EQ(out.lines[1].rfind("PARAM robot_frontlaser_side_offset", 0), 0u);
  EXPECT_EQ(out.lines[2].rfind("PARAM robot_frontlaser_angular_offset", 0), 0u);
  double previous = -1.0;
  size_t laser_index = 0;
  for (size_t i = 3; i < out.lines.size(); ++i) {
    const double t = stampOf(out.lines[i]);
    EXPECT_GE(t, previous) << out.lines[i];
    previous = t;
    if (out.lines[i].rfind("ROBOTLASER1", 0) == 0) laser_index = i;
  }
  // ODOM at 0, 0.02 and 0.04 s, then the scan of 0.05 s and its TRUEPOS, then ODOM at 0.06 s.
  EXPECT_EQ(laser_index, 6u);
  EXPECT_EQ(out.lines[7].rfind("TRUEPOS 1.000000 2.000000", 0), 0u);
  EXPECT_NEAR(stampOf(out.lines[8]), 0.06, 1e-9);
}

// The scan's odometry is interpolated to its stamp: halfway between the readings of 0.04 s
// (x = 0.04) and 0.06 s (x = 0.06) at 0.05 s; the laser pose adds the mount.
TEST(CarmenLogWriterTest, InterpolatesTheOdometryToTheScanStamp) {
  Recorded out;
  CarmenLogWriter writer([&](const std::string& l) { out.lines.push_back(l); }, 0.1, Pose2{});
  for (int i = 0; i <= 4; ++i) writer.odometry(0.02 * i, {0.02 * i, 0.0, 0.01 * i}, {});
  writer.laser(scanAt(0.05), {0.2, 0.0, 0.0}, {});
  writer.flush();
  const CarmenLog log = parseCarmenLog(out.text(), "w.clf");
  ASSERT_EQ(log.lasers, 1);
  for (const CarmenMessage& m : log.messages) {
    if (m.kind != CarmenMessage::Kind::kLaser) continue;
    EXPECT_NEAR(m.odometry.x, 0.05, 1e-6);
    EXPECT_NEAR(m.odometry.yaw, 0.025, 1e-6);
    EXPECT_NEAR(m.laser.x, 0.05 + 0.2 * std::cos(0.025), 1e-6);
  }
}

// No return is written as max range, and fov = (n - 1) * resolution, as CARMEN's readers
// (and OpenSLAM GMapping's) derive the beam angles from it; our reader reads it back.
TEST(CarmenLogWriterTest, NoReturnIsMaxRangeAndFovIsCarmens) {
  const std::string line = formatCarmenRobotLaser(scanAt(1.0), {}, {}, {});
  std::istringstream in(line);
  std::string tag;
  double type, start, fov, resolution, max_range, accuracy, mode, n;
  in >> tag >> type >> start >> fov >> resolution >> max_range >> accuracy >> mode >> n;
  EXPECT_DOUBLE_EQ(fov, 4 * 0.5);
  EXPECT_DOUBLE_EQ(fov / (n - 1), resolution);
  double r0, r1;
  in >> r0 >> r1;
  EXPECT_DOUBLE_EQ(r0, 2.0);
  EXPECT_DOUBLE_EQ(r1, 8.0);
  const CarmenLog log = parseCarmenLog(line, "one.clf");
  ASSERT_EQ(log.lasers, 1);
  EXPECT_TRUE(std::isinf(log.messages[0].scan.ranges[1]));
  EXPECT_DOUBLE_EQ(log.messages[0].scan.ranges[0], 2.0);
}

// ODOM lines wait only as long as a scan can last; without a lidar they are written at once.
TEST(CarmenLogWriterTest, OdometryWaitsOnlyForAScanDuration) {
  Recorded out;
  CarmenLogWriter writer([&](const std::string& l) { out.lines.push_back(l); }, 0.0, std::nullopt);
  writer.odometry(0.0, {}, {});
  writer.odometry(0.02, {}, {});
  EXPECT_EQ(out.lines.size(), 2u);
  Recorded held;
  CarmenLogWriter waiting([&](const std::string& l) { held.lines.push_back(l); }, 0.1,
                          std::nullopt);
  for (int i = 0; i <= 10; ++i) waiting.odometry(0.02 * i, {}, {});
  EXPECT_EQ(held.lines.size(), 6u);  // 0 .. 0.10 s written, 0.12 .. 0.20 s still held
}

}  // namespace
}  // namespace slamsim::core
