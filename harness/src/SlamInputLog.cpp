#include "harness/SlamInputLog.h"

#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <vector>

#include "slam_core/io/AtomicFile.h"

namespace slamsim::harness {

namespace {

constexpr char kHeader[] = "slamsim slam inputs 1\n";
// Record tags.
constexpr char kStart3d = 'S', kOdometry = 'O', kImu = 'I', kScanTruth = 'T', kScan = 'L',
               kCloud = 'C';
// No scan or cloud of this project comes near these; a larger count is a corrupt file.
constexpr std::uint32_t kMaxBeams = 1u << 20, kMaxPoints = 1u << 24;
constexpr size_t kPointBytes = 4 * sizeof(float) + sizeof(std::uint16_t);  // x y z time ring

static_assert(std::numeric_limits<double>::is_iec559, "the log stores IEEE doubles as they are");

// Reads fields off the file's bytes, naming the record that ended early.
class RecordReader {
 public:
  RecordReader(const std::string& path, const std::vector<char>& bytes)
      : path_(path), bytes_(bytes) {}

  bool atEnd() const { return pos_ == bytes_.size(); }
  void begin(std::int64_t index, const char* kind) {
    index_ = index;
    kind_ = kind;
  }

  void get(void* out, size_t n) {
    if (bytes_.size() - pos_ < n) fail("ends early");
    std::memcpy(out, bytes_.data() + pos_, n);
    pos_ += n;
  }
  template <typename T>
  T get() {
    T v;
    get(&v, sizeof v);
    return v;
  }
  core::Pose2 pose() {
    core::Pose2 p;
    p.x = get<double>();
    p.y = get<double>();
    p.yaw = get<double>();
    return p;
  }
  Eigen::Isometry3d isometry() {
    Eigen::Isometry3d t;
    get(t.matrix().data(), 16 * sizeof(double));
    return t;
  }
  // A count of items of `item_bytes` each, which the rest of the file must be able to hold
  // (checked before anything is allocated for them).
  std::uint32_t count(std::uint32_t limit, size_t item_bytes) {
    const auto n = get<std::uint32_t>();
    if (n > limit) fail("holds an impossible count " + std::to_string(n));
    if (static_cast<std::uint64_t>(n) * item_bytes > bytes_.size() - pos_) fail("ends early");
    return n;
  }
  std::string headerProblem() {
    const size_t n = sizeof kHeader - 1;
    if (bytes_.size() < n || std::memcmp(bytes_.data(), kHeader, n) != 0) {
      return path_ + ": not a slamsim SLAM input log (no \"slamsim slam inputs 1\" header)";
    }
    pos_ = n;
    return "";
  }
  [[noreturn]] void fail(const std::string& problem) const {
    throw core::IoError(path_ + ": record " + std::to_string(index_) + " (" + kind_ + ") " +
                        problem);
  }

 private:
  std::string path_;
  const std::vector<char>& bytes_;
  size_t pos_ = 0;
  std::int64_t index_ = 0;
  const char* kind_ = "";
};

std::vector<char> readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::IoError(path + ": cannot read the SLAM input log");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Reads one record after its tag and hands it to `sink` (null: only counted).
void readRecord(char tag, RecordReader& r, SlamInputSink* sink, SlamInputCounts& counts) {
  switch (tag) {
    case kStart3d: {
      const Eigen::Isometry3d t = r.isometry();
      if (sink) sink->start3d(t);
      return;
    }
    case kOdometry: {
      core::OdometryReading o;
      o.time = r.get<double>();
      o.pose = r.pose();
      if (r.get<std::uint8_t>() != 0) {
        core::Twist2 v;
        v.vx = r.get<double>();
        v.vy = r.get<double>();
        v.wz = r.get<double>();
        o.velocity = v;
      }
      ++counts.odometry;
      if (sink) sink->odometry(o);
      return;
    }
    case kImu: {
      core::ImuSample s;
      s.time = r.get<double>();
      r.get(s.accel.data(), 3 * sizeof(double));
      r.get(s.gyro.data(), 3 * sizeof(double));
      ++counts.imu;
      if (sink) sink->imu(s);
      return;
    }
    case kScanTruth: {
      const double start = r.get<double>();
      const core::Pose2 at_start = r.pose();
      const double end = r.get<double>();
      const core::Pose2 at_end = r.pose();
      if (sink) sink->scanTruth(start, at_start, end, at_end);
      return;
    }
    case kScan: {
      core::LidarScan s;
      s.time = r.get<double>();
      s.angle_min = r.get<double>();
      s.angle_increment = r.get<double>();
      s.range_min = r.get<double>();
      s.range_max = r.get<double>();
      s.ranges.resize(r.count(kMaxBeams, sizeof(double)));
      r.get(s.ranges.data(), s.ranges.size() * sizeof(double));
      s.beam_time.resize(r.count(kMaxBeams, sizeof(double)));
      r.get(s.beam_time.data(), s.beam_time.size() * sizeof(double));
      const core::Pose2 mount = r.pose();
      const core::Pose2 truth = r.pose();
      ++counts.scans;
      if (sink) sink->scan(s, mount, truth);
      return;
    }
    case kCloud: {
      core::PointCloud c;
      c.time = r.get<double>();
      c.duration = r.get<double>();
      c.points.resize(r.count(kMaxPoints, kPointBytes));
      for (core::PointCloud::Point& p : c.points) {
        p.x = r.get<float>();
        p.y = r.get<float>();
        p.z = r.get<float>();
        p.time = r.get<float>();
        p.ring = r.get<std::uint16_t>();
      }
      const Eigen::Isometry3d mount = r.isometry();
      core::StampedPose3 truth;
      truth.time = r.get<double>();
      r.get(truth.position.data(), 3 * sizeof(double));
      r.get(truth.orientation.coeffs().data(), 4 * sizeof(double));
      const core::Pose2 truth2d = r.pose();
      ++counts.clouds;
      if (sink) sink->cloud(c, mount, truth, truth2d);
      return;
    }
    default:
      r.fail("has an unknown tag");
  }
}

const char* kindOf(char tag) {
  switch (tag) {
    case kStart3d:
      return "start";
    case kOdometry:
      return "odometry";
    case kImu:
      return "imu";
    case kScanTruth:
      return "scan truth";
    case kScan:
      return "scan";
    case kCloud:
      return "3D scan";
    default:
      return "unknown";
  }
}

// Every record of the file's bytes, checked and counted, each handed to `sink` unless null.
SlamInputCounts readLog(const std::string& path, const std::vector<char>& bytes,
                        SlamInputSink* sink) {
  RecordReader r(path, bytes);
  const std::string problem = r.headerProblem();
  if (!problem.empty()) throw core::IoError(problem);
  SlamInputCounts counts;
  for (std::int64_t index = 0; !r.atEnd(); ++index) {
    r.begin(index, "tag");
    const char tag = r.get<char>();
    r.begin(index, kindOf(tag));
    readRecord(tag, r, sink, counts);
  }
  return counts;
}

}  // namespace

SlamInputLogWriter::SlamInputLogWriter(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw core::IoError(path + ": cannot create the SLAM input log");
  put(kHeader, sizeof kHeader - 1);
}

SlamInputLogWriter::~SlamInputLogWriter() {
  if (file_) std::fclose(file_);
}

void SlamInputLogWriter::put(const void* data, size_t bytes) {
  if (bytes > 0 && std::fwrite(data, 1, bytes, file_) != bytes) failed_ = true;
}

void SlamInputLogWriter::putPose(const core::Pose2& p) {
  put(p.x);
  put(p.y);
  put(p.yaw);
}

void SlamInputLogWriter::putIsometry(const Eigen::Isometry3d& t) {
  put(t.matrix().data(), 16 * sizeof(double));
}

void SlamInputLogWriter::start3d(const Eigen::Isometry3d& base_at_start) {
  put(kStart3d);
  putIsometry(base_at_start);
}

void SlamInputLogWriter::odometry(const core::OdometryReading& reading) {
  put(kOdometry);
  put(reading.time);
  putPose(reading.pose);
  put(static_cast<std::uint8_t>(reading.velocity ? 1 : 0));
  if (reading.velocity) {
    put(reading.velocity->vx);
    put(reading.velocity->vy);
    put(reading.velocity->wz);
  }
}

void SlamInputLogWriter::imu(const core::ImuSample& sample) {
  put(kImu);
  put(sample.time);
  put(sample.accel.data(), 3 * sizeof(double));
  put(sample.gyro.data(), 3 * sizeof(double));
}

void SlamInputLogWriter::scanTruth(double start, const core::Pose2& at_start, double end,
                                   const core::Pose2& at_end) {
  put(kScanTruth);
  put(start);
  putPose(at_start);
  put(end);
  putPose(at_end);
}

void SlamInputLogWriter::scan(const core::LidarScan& scan, const core::Pose2& laser_in_base,
                              const core::Pose2& truth_at_start) {
  put(kScan);
  put(scan.time);
  put(scan.angle_min);
  put(scan.angle_increment);
  put(scan.range_min);
  put(scan.range_max);
  put(static_cast<std::uint32_t>(scan.ranges.size()));
  put(scan.ranges.data(), scan.ranges.size() * sizeof(double));
  put(static_cast<std::uint32_t>(scan.beam_time.size()));
  put(scan.beam_time.data(), scan.beam_time.size() * sizeof(double));
  putPose(laser_in_base);
  putPose(truth_at_start);
}

void SlamInputLogWriter::cloud(const core::PointCloud& cloud,
                               const Eigen::Isometry3d& sensor_in_base,
                               const core::StampedPose3& truth, const core::Pose2& truth2d) {
  put(kCloud);
  put(cloud.time);
  put(cloud.duration);
  put(static_cast<std::uint32_t>(cloud.points.size()));
  for (const core::PointCloud::Point& p : cloud.points) {
    put(p.x);
    put(p.y);
    put(p.z);
    put(p.time);
    put(p.ring);
  }
  putIsometry(sensor_in_base);
  put(truth.time);
  put(truth.position.data(), 3 * sizeof(double));
  put(truth.orientation.coeffs().data(), 4 * sizeof(double));
  putPose(truth2d);
}

void SlamInputLogWriter::close() {
  if (!file_) return;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (failed_ || !closed) throw core::IoError(path_ + ": writing the SLAM input log failed");
}

SlamInputLog SlamInputLog::load(const std::string& path) {
  SlamInputLog log;
  log.path_ = path;
  log.bytes_ = readAll(path);
  log.counts_ = readLog(path, log.bytes_, nullptr);
  return log;
}

void SlamInputLog::replay(SlamInputSink& sink) const { readLog(path_, bytes_, &sink); }

}  // namespace slamsim::harness
