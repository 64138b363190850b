#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "TestPaths.h"
#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/CarmenLogReader.h"

namespace slamsim::core {
namespace {

std::string flaser(int n, double value, double time) {
  std::string line = "FLASER " + std::to_string(n);
  for (int i = 0; i < n; ++i) line += " " + std::to_string(value);
  return line + " 1 2 0.5 1 2 0.5 " + std::to_string(time) + " host 0\n";
}

TEST(CarmenLogReaderTest, ReadsOdomFlaserRobotLaserAndTruePos) {
  const std::string text =
      "# comment\nPARAM robot_frontlaser_offset 0.0 nohost 0\n"
      "ODOM 0.5 -1.0 0.1 0.3 0.05 0 100.000001 nohost 0\n" +
      flaser(180, 2.0, 100.1) +
      "ROBOTLASER1 0 -1.5 3.0 0.75 8.0 0.01 0 5 1 2 0 8 3 0 1 2 0.1 1 2 0.1 0.2 0.3 0 0 0 "
      "100.2 slamsim 100.2\n"
      "TRUEPOS 1 2 0.3 1.1 2.1 0.31 100.3 slamsim 100.3\n";
  const CarmenLog log = parseCarmenLog(text, "t.clf");
  ASSERT_EQ(log.messages.size(), 4u);
  EXPECT_EQ(log.lasers, 2);
  EXPECT_EQ(log.odometry, 1);
  const CarmenMessage& odom = log.messages[0];
  EXPECT_DOUBLE_EQ(odom.odometry.x, 0.5);
  EXPECT_DOUBLE_EQ(odom.velocity.vx, 0.3);
  EXPECT_DOUBLE_EQ(odom.time, 100.000001);
  const CarmenMessage& fl = log.messages[1];
  ASSERT_EQ(fl.scan.ranges.size(), 180u);
  EXPECT_DOUBLE_EQ(fl.scan.angle_min, -M_PI / 2);
  EXPECT_NEAR(fl.scan.angle_increment, M_PI / 180.0, 1e-15);  // 1-degree steps from -90
  EXPECT_DOUBLE_EQ(fl.laser.yaw, 0.5);
  const CarmenMessage& rl = log.messages[2];
  ASSERT_EQ(rl.scan.ranges.size(), 5u);
  EXPECT_DOUBLE_EQ(rl.scan.angle_min, -1.5);
  EXPECT_DOUBLE_EQ(rl.scan.angle_increment, 0.75);
  EXPECT_TRUE(std::isinf(rl.scan.ranges[2]));  // 0 = no return
  EXPECT_TRUE(std::isinf(rl.scan.ranges[3]));  // at range_max = no return
  EXPECT_DOUBLE_EQ(rl.scan.ranges[4], 3.0);
  EXPECT_DOUBLE_EQ(rl.velocity.wz, 0.3);
  EXPECT_DOUBLE_EQ(log.messages[3].truth.yaw, 0.3);
}

TEST(CarmenLogReaderTest, KeepsStampsButGivesAMonotonicClock) {
  const std::string text = flaser(180, 1.0, 10.0) + flaser(180, 1.0, 9.5) + flaser(180, 1.0, 10.2);
  const CarmenLog log = parseCarmenLog(text, "t.clf");
  EXPECT_DOUBLE_EQ(log.messages[1].time, 9.5);
  EXPECT_DOUBLE_EQ(log.messages[1].monotonic_time, 10.0);
  EXPECT_DOUBLE_EQ(log.messages[2].monotonic_time, 10.2);
}

TEST(CarmenLogReaderTest, FindsTheNoReturnSentinelFromTheData) {
  std::string text = flaser(180, 1.5, 1.0) + flaser(180, 81.83, 2.0);
  const CarmenLog log = parseCarmenLog(text, "t.clf");
  EXPECT_DOUBLE_EQ(log.no_return_range, 81.83);
  EXPECT_TRUE(std::isinf(log.messages[1].scan.ranges[0]));
  EXPECT_DOUBLE_EQ(log.messages[0].scan.ranges[0], 1.5);
}

TEST(CarmenLogReaderTest, MalformedLinesNameFileAndLine) {
  try {
    parseCarmenLog("ODOM 1 2 3 4 5 6 7 host 0\nFLASER 180 1 2 3\n", "bad.clf");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.clf:2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseCarmenLog("ODOM 1 x 3 4 5 6 7 host 0\n", "bad.clf"), IoError);
  EXPECT_THROW(readCarmenLog("/nonexistent.clf.bz2"), IoError);
}

std::string carmenDir() {
  const char* env = std::getenv("SLAMSIM_CARMEN_DIR");
  return env ? env : test::sourceDir() + "/../shared/data/carmen";
}

TEST(CarmenLogReaderTest, FreiburgLogsReadWithTheirQuirks) {
  const std::string intel = carmenDir() + "/intel.clf.bz2";
  if (std::getenv("SLAMSIM_CARMEN_DIR") == nullptr && !std::ifstream(intel).good()) {
    GTEST_SKIP() << "no Freiburg logs in " << carmenDir() << " (ci/fetch-carmen-logs.sh)";
  }
  const CarmenLog log = readCarmenLog(intel);
  EXPECT_EQ(log.lasers, 13631);
  EXPECT_EQ(log.odometry, 26915);
  EXPECT_NEAR(log.no_return_range, 81.83, 0.01);
  size_t no_return = 0, backwards = 0;
  double previous = 0.0;
  for (const CarmenMessage& m : log.messages) {
    for (double r : m.scan.ranges) no_return += std::isinf(r);
    if (m.kind == CarmenMessage::Kind::kLaser) {
      backwards += m.time < previous;
      previous = m.time;
    }
  }
  EXPECT_EQ(no_return, 68313u);
  EXPECT_EQ(backwards, 631u);
  const CarmenLog aces = readCarmenLog(carmenDir() + "/aces.clf.bz2");
  EXPECT_EQ(aces.lasers, 7374);
  EXPECT_DOUBLE_EQ(aces.no_return_range, 50.0);
}

}  // namespace
}  // namespace slamsim::core
