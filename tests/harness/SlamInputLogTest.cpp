#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "harness/recording/SlamInputLog.h"
#include "slam_core/io/AtomicFile.h"

namespace slamsim::harness {
namespace {

// Keeps what it is fed, as text of the exact bits, in call order.
class Capture : public SlamInputSink {
 public:
  std::vector<std::string> calls;

  void start3d(const Eigen::Isometry3d& t) override { calls.push_back("S" + bits(t.matrix())); }
  void scanTruth(double a, const core::Pose2& pa, double b, const core::Pose2& pb) override {
    calls.push_back("T" + bits(a) + pose(pa) + bits(b) + pose(pb));
  }
  void message(const core::SlamMessage& m, const MessageTruth& truth) override {
    std::string out = std::visit([](const auto& v) { return text(v); }, m);
    if (truth.base3d) {
      out += bits(truth.base3d->time) + bits(truth.base3d->position) +
             bits(truth.base3d->orientation.coeffs());
    }
    if (truth.base2d) out += pose(*truth.base2d);
    calls.push_back(out);
  }

 private:
  static std::string text(const core::OdometryReading& r) {
    std::string s = "O" + bits(r.time) + pose(r.pose);
    if (r.velocity) s += bits(r.velocity->vx) + bits(r.velocity->vy) + bits(r.velocity->wz);
    return s;
  }
  static std::string text(const core::ImuSample& s) {
    return "I" + bits(s.time) + bits(s.accel) + bits(s.gyro);
  }
  static std::string text(const core::ScanMessage& m) {
    const core::LidarScan& s = m.scan;
    std::string out = "L" + bits(s.time) + bits(s.angle_min) + bits(s.angle_increment) +
                      bits(s.range_min) + bits(s.range_max);
    for (double r : s.ranges) out += bits(r);
    out += "|";
    for (double b : s.beam_time) out += bits(b);
    return out + pose(m.laser_in_base);
  }
  static std::string text(const core::CloudMessage& m) {
    const core::PointCloud& c = m.cloud;
    std::string out = "C" + bits(c.time) + bits(c.duration);
    for (const auto& p : c.points) {
      out += bits(p.x) + bits(p.y) + bits(p.z) + bits(p.time) + std::to_string(p.ring) + ",";
    }
    return out + bits(m.sensor_in_base.matrix());
  }
  static std::string text(const core::TotalStationMessage& m) {
    const core::TotalStationObservation& o = m.observation;
    return "P" + bits(o.time) + o.station + "|" + o.target + "|" + bits(o.horizontal_angle) +
           bits(o.vertical_angle) + bits(o.slope_distance) + bits(o.position) +
           bits(m.station_position);
  }
  static std::string text(const core::RgbdFrame& f) {
    const core::CameraIntrinsics& k = f.intrinsics;
    std::string out = "R" + bits(f.time) + bits(k.width) + bits(k.height) + bits(k.fx) +
                      bits(k.fy) + bits(k.cx) + bits(k.cy);
    for (std::uint8_t c : f.rgb) out += bits(c);
    out += "|";
    for (std::uint16_t d : f.depth) out += bits(d);
    return out;
  }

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

MessageTruth truth2d(const core::Pose2& base) {
  MessageTruth t;
  t.base2d = base;
  return t;
}

// One of each record, with values text could not carry exactly.
void feedEverything(SlamInputSink& sink) {
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  start.translation() << 0.1, 1.0 / 3.0, 0.05;
  start.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  sink.start3d(start);
  sink.message(core::OdometryReading{0.0, {0.95, 1.2, -0.0}, std::nullopt}, {});
  sink.message(
      core::OdometryReading{
          0.02, {0.95 + 1e-17, 1.2, std::nextafter(M_PI, 0.0)}, core::Twist2{0.4, -0.0, 1e-300}},
      {});
  sink.message(core::ImuSample{0.004, {0.0, 0.0, 9.81}, {1e-5, -2e-5, 0.1}}, {});
  sink.scanTruth(0.0, {1, 2, 3}, 0.0625, {1.1, 2.1, 3.1});
  core::LidarScan scan;
  scan.time = 0.1;
  scan.angle_min = -M_PI;
  scan.angle_increment = 2 * M_PI / 360;
  scan.range_min = 0.1;
  scan.range_max = 12.0;
  scan.ranges = {1.0 / 7.0, core::LidarScan::kNoReturn, 11.999999999999998};
  scan.beam_time = {0.0, 0.0001736111111111111, 0.00034722222222222224};
  sink.message(core::ScanMessage{scan, {0.1, 0.0, 0.0}}, truth2d({0.95, 1.2, 0.0}));
  core::TotalStationMessage sighting;
  sighting.observation.time = 0.15;
  sighting.observation.station = "TS1";
  sighting.observation.target = "prism";
  sighting.observation.horizontal_angle = 2 * M_PI - 1e-12;
  sighting.observation.vertical_angle = M_PI / 2;
  sighting.observation.slope_distance = 12.345678901234567;
  sighting.observation.position << 3.0, -1.0 / 3.0, 0.4;
  sighting.station_position << -2.0, 7.5, 1.25;
  sink.message(sighting, {});
  core::RgbdFrame frame;
  frame.time = 0.18;
  frame.intrinsics = {2, 1, 1.5, 1.5, 0.5, 0.25};
  frame.rgb = {0, 127, 255, 1, 2, 3};
  frame.depth = {0, 65535};
  sink.message(frame, {});
  core::PointCloud cloud;
  cloud.time = 0.2;
  cloud.duration = 0.1;
  cloud.points = {{1.5f, -2.25f, 0.125f, 0.01f, 3}, {1e-30f, 7.0f, -0.0f, 0.099f, 15}};
  MessageTruth truth = truth2d({4.0, 5.0, 0.7});
  truth.base3d.emplace();
  truth.base3d->time = 0.3;
  truth.base3d->position << 4.0, 5.0, 0.2;
  truth.base3d->orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX()));
  sink.message(core::CloudMessage{cloud, start}, truth);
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
  using core::MessageKind;
  EXPECT_EQ(counts.of(MessageKind::kOdometry), 2);
  EXPECT_EQ(counts.of(MessageKind::kImu), 1);
  EXPECT_EQ(counts.of(MessageKind::kLidar2d), 1);
  EXPECT_EQ(counts.of(MessageKind::kLidar3d), 1);
  EXPECT_EQ(counts.of(MessageKind::kTotalStation), 1);
  EXPECT_EQ(counts.of(MessageKind::kRgbd), 1);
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
  EXPECT_EQ(readError(cut), cut + ": record 8 (lidar3d) ends early");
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
  EXPECT_NE(readError(count).find("record 0 (lidar2d) holds an impossible count 2147483648"),
            std::string::npos);
  EXPECT_NE(readError(tempPath("inputs_missing.bin")).find("cannot read"), std::string::npos);
  for (const std::string& p : {whole, cut, foreign, tag, count}) std::filesystem::remove(p);
}

// The records of the first recordings keep their layout (docs/RECORDING.md): an odometry record
// written field by field reads back as that reading.
TEST(SlamInputLogTest, OdometryRecordHasTheDocumentedLayout) {
  std::string bytes = "slamsim slam inputs 1\n";
  const auto append = [&bytes](const auto& value) {
    bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
  };
  bytes += 'O';
  for (double v : {0.5, 1.0, -2.0, 0.25}) append(v);  // time, x, y, yaw
  append(std::uint8_t{1});
  for (double v : {0.3, 0.0, -0.1}) append(v);  // vx, vy, wz
  const std::string path = tempPath("inputs_layout.bin");
  core::writeFileAtomically(path, bytes);
  struct Last : SlamInputSink {
    std::optional<core::SlamMessage> got;
    void start3d(const Eigen::Isometry3d&) override {}
    void scanTruth(double, const core::Pose2&, double, const core::Pose2&) override {}
    void message(const core::SlamMessage& m, const MessageTruth&) override { got = m; }
  } sink;
  SlamInputLog::load(path).replay(sink);
  ASSERT_TRUE(sink.got.has_value());
  const auto& o = std::get<core::OdometryReading>(*sink.got);
  EXPECT_EQ(o.time, 0.5);
  EXPECT_EQ(o.pose.y, -2.0);
  EXPECT_EQ(o.pose.yaw, 0.25);
  ASSERT_TRUE(o.velocity.has_value());
  EXPECT_EQ(o.velocity->wz, -0.1);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace slamsim::harness
