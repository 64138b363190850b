// The sensors/ folder of a recorded run, file by file, as docs/RECORDING.md specifies it: a few
// synthetic messages in, the exact bytes out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/recording/SensorRecorder.h"
#include "harness/recording/SensorRecords.h"
#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/PcdFile.h"
#include "slam_core/io/PngImage.h"

namespace slamsim::harness {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test, so tests (and test binaries running at once) never share files.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = ::testing::TempDir() + "/sensor_recorder_XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Odometry of a base driving along x at 10 m/s with a constant offset in y and yaw.
core::Pose2 odomAt(double t) { return {10.0 * t, 1.0, 0.1}; }
const core::Twist2 kVelocity{10.0, 0.0, 0.5};

core::LidarScan threeBeamScan(double time) {
  core::LidarScan scan;
  scan.time = time;
  scan.angle_min = -0.1;
  scan.angle_increment = 0.1;
  scan.range_max = 5.0;
  scan.ranges = {1.0, core::LidarScan::kNoReturn, 2.5};
  scan.beam_time = {0.0, 0.01, 0.02};
  return scan;
}

class SensorRecorderTest : public ::testing::Test {
 protected:
  ScratchDir scratch_;
  std::string dir_ = scratch_.path() + "/run/sensors";
  std::string read(const std::string& name) const { return core::readFile(dir_ + "/" + name); }
};

TEST_F(SensorRecorderTest, CarmenLogHoldsParamsThenEveryLineInTimeOrder) {
  SensorRecorder recorder(dir_);
  recorder.startLaser({0.05, 0.0, 0.0}, 0.1);
  for (double t : {0.0, 0.05, 0.1, 0.15}) recorder.carmen().odometry(t, odomAt(t), kVelocity);
  // Stamped at 0.07, between the ODOM readings at 0.05 and 0.1, delivered after the one at 0.15.
  recordLaser(recorder, threeBeamScan(0.07), {0.05, 0.0, 0.0}, {0.71, 0.99, 0.12});
  recorder.carmen().odometry(0.2, odomAt(0.2), kVelocity);
  recorder.close();

  const std::vector<std::string> lines = linesOf(read("log.clf"));
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0].rfind("# ", 0), 0u) << "a comment line says what the log holds";
  const std::vector<std::string> expected = {
      "PARAM robot_frontlaser_offset 0.050000 slamsim 0",
      "PARAM robot_frontlaser_side_offset 0.000000 slamsim 0",
      "PARAM robot_frontlaser_angular_offset 0.000000 slamsim 0",
      "ODOM 0.000000 1.000000 0.100000 10.000000 0.500000 0.000000 0.000000 slamsim 0.000000",
      "ODOM 0.500000 1.000000 0.100000 10.000000 0.500000 0.000000 0.050000 slamsim 0.050000",
      // Base pose interpolated to 0.07 (x = 0.7); laser pose = base pose with the 5 cm mount
      // along yaw 0.1; the beam without a return written as max range (5.000).
      "ROBOTLASER1 0 -0.100000 0.200000 0.100000 5.000 0.010 0 3 1.000 5.000 2.500 0 0.749750 "
      "1.004992 0.100000 0.700000 1.000000 0.100000 10.000000 0.500000 0.000 0.000 0.000 "
      "0.070000 slamsim 0.070000",
      "TRUEPOS 0.710000 0.990000 0.120000 0.700000 1.000000 0.100000 0.070000 slamsim 0.070000",
      "ODOM 1.000000 1.000000 0.100000 10.000000 0.500000 0.000000 0.100000 slamsim 0.100000",
      "ODOM 1.500000 1.000000 0.100000 10.000000 0.500000 0.000000 0.150000 slamsim 0.150000",
      // Held back for a scan that could still come; close() writes them.
      "ODOM 2.000000 1.000000 0.100000 10.000000 0.500000 0.000000 0.200000 slamsim 0.200000",
  };
  EXPECT_EQ(std::vector<std::string>(lines.begin() + 1, lines.end()), expected);
}

TEST_F(SensorRecorderTest, OdometryOnlyLogHasNoLaserParams) {
  SensorRecorder recorder(dir_);
  recorder.carmen().odometry(0.0, {0.0, 0.0, 0.0}, {});
  recorder.carmen().odometry(0.02, {0.01, -0.02, -0.5}, {0.5, 0.0, -0.25});
  recorder.close();
  const std::vector<std::string> lines = linesOf(read("log.clf"));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0][0], '#');
  EXPECT_EQ(lines[1],
            "ODOM 0.000000 0.000000 0.000000 0.000000 0.000000 0.000000 0.000000 slamsim 0.000000");
  EXPECT_EQ(lines[2],
            "ODOM 0.010000 -0.020000 -0.500000 0.500000 -0.250000 0.000000 0.020000 slamsim "
            "0.020000");
}

TEST_F(SensorRecorderTest, LaserBeamTimesGiveTheFirstAndLastBeamOffsets) {
  SensorRecorder recorder(dir_);
  recorder.startLaser({}, 0.1);
  recordLaser(recorder, threeBeamScan(0.07), {}, {});
  core::LidarScan later = threeBeamScan(0.17);
  later.beam_time = {0.001, 0.0015, 0.0625};
  recordLaser(recorder, later, {}, {});
  recorder.close();
  EXPECT_EQ(read("laser_beam_times.csv"),
            "t,beams,first_offset_s,last_offset_s\n"
            "0.070000,3,0.000000000,0.020000000\n"
            "0.170000,3,0.001000000,0.062500000\n");
}

TEST_F(SensorRecorderTest, ImuEncoderAndTotalStationCsvHaveTheDocumentedColumns) {
  SensorRecorder recorder(dir_);
  core::ImuSample imu;
  imu.time = 0.005;
  imu.accel = {0.1, -0.2, 9.81};
  imu.gyro = {0.001, 0.0, -0.5};
  recordImu(recorder, imu);
  imu.time = 0.01;
  imu.accel = {1.23456789012, 0.0, 0.0};  // nine significant digits survive
  imu.gyro = {1e-10, 0.0, 0.0};
  recordImu(recorder, imu);
  core::WheelEncoderSample ticks;
  ticks.time = 0.02;
  ticks.ticks = {1, -2, 3, 4000000000LL};  // beyond 32 bits
  recordEncoders(recorder, ticks);
  core::TotalStationObservation ts;
  ts.time = 1.5;
  ts.station = "TS1";
  ts.target = "prism";
  ts.horizontal_angle = 1.2345678901234;
  ts.vertical_angle = M_PI / 2;
  ts.slope_distance = 12.3456789;
  ts.position = {1.0, 2.0, 0.3};
  recordTotalStation(recorder, ts);
  ts.target = "CP1";
  recordTotalStation(recorder, ts);
  recorder.close();

  EXPECT_EQ(read("imu.csv"),
            "t,ax,ay,az,gx,gy,gz\n"
            "0.005000,0.1,-0.2,9.81,0.001,0,-0.5\n"
            "0.010000,1.23456789,0,0,1e-10,0,0\n");
  EXPECT_EQ(read("encoders.csv"),
            "t,front_left,front_right,rear_left,rear_right\n"
            "0.020000,1,-2,3,4000000000\n");
  EXPECT_EQ(read("total_station.csv"),
            "t,target,hz_rad,v_rad,slope_m,x,y,z\n"
            "1.500000,prism,1.2345678901,1.5707963268,12.345679,1.000000,2.000000,0.300000\n"
            "1.500000,CP1,1.2345678901,1.5707963268,12.345679,1.000000,2.000000,0.300000\n");
}

TEST_F(SensorRecorderTest, Lidar3dCloudsAreNumberedPcdFilesWithAnIndex) {
  SensorRecorder recorder(dir_);
  core::PointCloud first;
  first.time = 0.1;
  first.points.push_back({1.0f, 2.0f, 3.0f, 0.0f, 0});
  first.points.push_back({-1.0f, 0.5f, 0.25f, 0.05f, 7});
  core::PointCloud second;
  second.time = 0.2;  // a scan with no returns
  recordLidar3d(recorder, first);
  recordLidar3d(recorder, second);
  recorder.close();

  EXPECT_EQ(read("lidar3d.csv"),
            "t,file,points\n"
            "0.100000,lidar3d/000000.pcd,2\n"
            "0.200000,lidar3d/000001.pcd,0\n");
  EXPECT_EQ(read("lidar3d/000000.pcd"), core::encodePcd(first));
  EXPECT_EQ(read("lidar3d/000001.pcd"), core::encodePcd(second));
  const core::PointCloud back = core::decodePcd(read("lidar3d/000000.pcd"));
  ASSERT_EQ(back.points.size(), 2u);
  EXPECT_EQ(back.points[1].x, -1.0f);
  EXPECT_EQ(back.points[1].ring, 7);
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir_ + "/lidar3d")) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"000000.pcd", "000001.pcd"}));  // no temp files
}

TEST_F(SensorRecorderTest, RgbdFramesAreDepthAndRgbPngsWithIntrinsicsInTheIndex) {
  SensorRecorder recorder(dir_);
  core::RgbdFrame frame;
  frame.time = 1.0 / 30.0;
  frame.intrinsics = {3, 2, 525.0, 525.5, 1.0, 0.5};
  frame.depth = {0, 1000, 65535, 1, 2, 3};  // mm; 0 = no measurement
  frame.rgb = {255, 0, 0, 0, 255, 0, 0, 0, 255, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  recordRgbd(recorder, frame);
  recorder.close();

  EXPECT_EQ(read("rgbd.csv"),
            "t,depth,rgb,width,height,fx,fy,cx,cy\n"
            "0.033333,depth/000000.png,rgb/000000.png,3,2,525.000000,525.500000,1.000000,"
            "0.500000\n");
  const core::DecodedPng depth = core::decodePng(read("depth/000000.png"));
  EXPECT_EQ(depth.width, 3);
  EXPECT_EQ(depth.height, 2);
  EXPECT_EQ(depth.channels, 1);
  EXPECT_EQ(depth.bit_depth, 16);
  EXPECT_EQ(depth.samples, frame.depth);
  const core::DecodedPng rgb = core::decodePng(read("rgb/000000.png"));
  EXPECT_EQ(rgb.channels, 3);
  EXPECT_EQ(rgb.bit_depth, 8);
  EXPECT_EQ(rgb.samples, std::vector<std::uint16_t>(frame.rgb.begin(), frame.rgb.end()));
}

// A stream the recorder knows nothing about: a CSV with its header once, and numbered files in
// a folder created on first use; files of streams nobody wrote do not exist.
TEST_F(SensorRecorderTest, AnyStreamWritesLinesAndNumberedFiles) {
  SensorRecorder recorder(dir_);
  recorder.appendLine("wind.csv", "t,speed\n", "0.5,3.25");
  recorder.appendLine("wind.csv", "t,speed\n", "1.0,4");
  EXPECT_EQ(recorder.nextIndex("gusts"), 0);
  EXPECT_EQ(recorder.nextIndex("gusts"), 1);
  EXPECT_EQ(recorder.nextIndex("calm"), 0);
  recorder.writeFile("gusts/000001.bin", "abc");
  recorder.close();
  EXPECT_EQ(read("wind.csv"), "t,speed\n0.5,3.25\n1.0,4\n");
  EXPECT_EQ(read("gusts/000001.bin"), "abc");
  EXPECT_FALSE(fs::exists(dir_ + "/imu.csv"));
  EXPECT_TRUE(fs::exists(dir_ + "/log.clf"));
}

TEST_F(SensorRecorderTest, CloseReportsAWriteThatFailed) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "needs /dev/full";
  fs::create_directories(dir_);
  fs::create_symlink("/dev/full", dir_ + "/imu.csv");  // every write to it fails: disk full
  SensorRecorder recorder(dir_);
  recordImu(recorder, core::ImuSample{});
  EXPECT_THROW(recorder.close(), core::IoError);
}

}  // namespace
}  // namespace slamsim::harness
