#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "harness/SlamInputLog.h"
#include "slam_core/io/AtomicFile.h"

namespace slamsim::harness {
namespace {

// Keeps what it is fed, as text of the exact bits, in call order.
class Capture : public SlamInputSink {
 public:
  std::vector<std::string> calls;

  void start3d(const Eigen::Isometry3d& t) override { calls.push_back("S" + bits(t.matrix())); }
  void odometry(const core::OdometryReading& r) override {
    std::string s = "O" + bits(r.time) + pose(r.pose);
    if (r.velocity) s += bits(r.velocity->vx) + bits(r.velocity->vy) + bits(r.velocity->wz);
    calls.push_back(s);
  }
  void imu(const core::ImuSample& s) override {
    calls.push_back("I" + bits(s.time) + bits(s.accel) + bits(s.gyro));
  }
  void scanTruth(double a, const core::Pose2& pa, double b, const core::Pose2& pb) override {
    calls.push_back("T" + bits(a) + pose(pa) + bits(b) + pose(pb));
  }
  void scan(const core::LidarScan& s, const core::Pose2& m, const core::Pose2& t) override {
    std::string out = "L" + bits(s.time) + bits(s.angle_min) + bits(s.angle_increment) +
                      bits(s.range_min) + bits(s.range_max);
    for (double r : s.ranges) out += bits(r);
    out += "|";
    for (double b : s.beam_time) out += bits(b);
    calls.push_back(out + pose(m) + pose(t));
  }
  void cloud(const core::PointCloud& c, const Eigen::Isometry3d& m, const core::StampedPose3& t,
             const core::Pose2& t2) override {
    std::string out = "C" + bits(c.time) + bits(c.duration);
    for (const auto& p : c.points) {
      out += bits(p.x) + bits(p.y) + bits(p.z) + bits(p.time) + std::to_string(p.ring) + ",";
    }
    calls.push_back(out + bits(m.matrix()) + bits(t.time) + bits(t.position) +
                    bits(t.orientation.coeffs()) + pose(t2));
  }

 private:
  template <typename T>
  static std::string bits(const T& v) {
    if constexpr (std::is_arithmetic_v<T>) {
      unsigned char b[sizeof(T)];
      std::memcpy(b, &v, sizeof v);
      std::string s;
      for (unsigned char c : b) s += std::to_string(c) + ".";
      return s;
    } else {
      std::string s;
      for (int i = 0; i < v.size(); ++i) s += bits(v.data()[i]);
      return s;
    }
  }
  static std::string pose(const core::Pose2& p) { return bits(p.x) + bits(p.y) + bits(p.yaw); }
};

// One of each record, with values text could not carry exactly.
void feedEverything(SlamInputSink& sink) {
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  start.translation() << 0.1, 1.0 / 3.0, 0.05;
  start.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  sink.start3d(start);
  sink.odometry({0.0, {0.95, 1.2, -0.0}, std::nullopt});
  sink.odometry(
      {0.02, {0.95 + 1e-17, 1.2, std::nextafter(M_PI, 0.0)}, core::Twist2{0.4, -0.0, 1e-300}});
  sink.imu({0.004, {0.0, 0.0, 9.81}, {1e-5, -2e-5, 0.1}});
  sink.scanTruth(0.0, {1, 2, 3}, 0.0625, {1.1, 2.1, 3.1});
  core::LidarScan scan;
  scan.time = 0.1;
  scan.angle_min = -M_PI;
  scan.angle_increment = 2 * M_PI / 360;
  scan.range_min = 0.1;
  scan.range_max = 12.0;
  scan.ranges = {1.0 / 7.0, core::LidarScan::kNoReturn, 11.999999999999998};
  scan.beam_time = {0.0, 0.0001736111111111111, 0.00034722222222222224};
  sink.scan(scan, {0.1, 0.0, 0.0}, {0.95, 1.2, 0.0});
  core::PointCloud cloud;
  cloud.time = 0.2;
  cloud.duration = 0.1;
  cloud.points = {{1.5f, -2.25f, 0.125f, 0.01f, 3}, {1e-30f, 7.0f, -0.0f, 0.099f, 15}};
  core::StampedPose3 truth;
  truth.time = 0.3;
  truth.position << 4.0, 5.0, 0.2;
  truth.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX()));
  sink.cloud(cloud, start, truth, {4.0, 5.0, 0.7});
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("slamsim_" + name)).string();
}

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SlamInputLogTest, EveryRecordReadsBackBitForBitInOrder) {
  const std::string path = tempPath("inputs_roundtrip.bin");
  Capture direct;
  feedEverything(direct);
  {
    SlamInputLogWriter writer(path);
    feedEverything(writer);
    writer.close();
  }
  Capture replayed;
  const SlamInputLog log = SlamInputLog::load(path);
  log.replay(replayed);
  const SlamInputCounts counts = log.counts();
  EXPECT_EQ(replayed.calls, direct.calls);
  EXPECT_EQ(counts.odometry, 2);
  EXPECT_EQ(counts.imu, 1);
  EXPECT_EQ(counts.scans, 1);
  EXPECT_EQ(counts.clouds, 1);
  Capture again;  // a loaded log feeds the same calls each time
  log.replay(again);
  EXPECT_EQ(again.calls, direct.calls);
  std::filesystem::remove(path);
}

std::string readError(const std::string& path) {
  Capture sink;
  try {
    SlamInputLog::load(path).replay(sink);
  } catch (const core::IoError& e) {
    return e.what();
  }
  return "";
}

TEST(SlamInputLogTest, CutShortForeignOrCorruptFilesNameTheRecord) {
  const std::string whole = tempPath("inputs_whole.bin");
  {
    SlamInputLogWriter writer(whole);
    feedEverything(writer);
    writer.close();
  }
  const std::string bytes = bytesOf(whole);
  const std::string cut = tempPath("inputs_cut.bin");
  core::writeFileAtomically(cut, bytes.substr(0, bytes.size() - 5));
  EXPECT_EQ(readError(cut), cut + ": record 6 (3D scan) ends early");
  const std::string foreign = tempPath("inputs_foreign.bin");
  core::writeFileAtomically(foreign, "ROBOTLASER1 0 0 0\n");
  EXPECT_NE(readError(foreign).find("not a slamsim SLAM input log"), std::string::npos);
  const std::string tag = tempPath("inputs_tag.bin");
  core::writeFileAtomically(tag, bytes.substr(0, 22) + "Z");
  EXPECT_EQ(readError(tag), tag + ": record 0 (unknown) has an unknown tag");
  // A scan claiming 2^31 beams: refused before anything is allocated for them.
  std::string huge = bytes.substr(0, 22) + "L" + std::string(5 * sizeof(double), '\0');
  huge += std::string("\0\0\0\x80", 4);
  const std::string count = tempPath("inputs_count.bin");
  core::writeFileAtomically(count, huge);
  EXPECT_NE(readError(count).find("record 0 (scan) holds an impossible count 2147483648"),
            std::string::npos);
  EXPECT_NE(readError(tempPath("inputs_missing.bin")).find("cannot read"), std::string::npos);
  for (const std::string& p : {whole, cut, foreign, tag, count}) std::filesystem::remove(p);
}

}  // namespace
}  // namespace slamsim::harness
