#include "harness/recording/SensorRecorder.h"

#include <filesystem>

#include "slam_core/io/AtomicFile.h"
#include "slam_core/io/PcdFile.h"
#include "slam_core/io/PngImage.h"

namespace slamsim::harness {

SensorRecorder::SensorRecorder(const std::string& sensors_dir) : dir_(sensors_dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw core::IoError("cannot create " + dir_ + ": " + ec.message());
  open(clf_, "log.clf",
       "# CARMEN log written by slamsim: ODOM (wheel odometry), ROBOTLASER1 (2D lidar; max "
       "range = no return), TRUEPOS (ground truth), in time order\n");
}

void SensorRecorder::startLaser(const core::Pose2& mount, double scan_duration) {
  carmen_ = std::make_unique<core::CarmenLogWriter>(
      [this](const std::string& line) { failed_ |= std::fputs(line.c_str(), clf_.get()) < 0; },
      scan_duration, mount);
}

core::CarmenLogWriter& SensorRecorder::carmen() {
  if (!carmen_) {  // no 2D lidar: odometry only, written at once
    carmen_ = std::make_unique<core::CarmenLogWriter>(
        [this](const std::string& line) { failed_ |= std::fputs(line.c_str(), clf_.get()) < 0; },
        0.0, std::nullopt);
  }
  return *carmen_;
}

SensorRecorder::~SensorRecorder() = default;

std::FILE* SensorRecorder::open(std::unique_ptr<std::FILE, int (*)(std::FILE*)>& file,
                                const char* name, const char* header) {
  if (!file) {
    const std::string path = dir_ + "/" + name;
    file.reset(std::fopen(path.c_str(), "w"));
    if (!file) throw core::IoError("cannot write " + path);
    failed_ |= std::fputs(header, file.get()) < 0;
  }
  return file.get();
}

void SensorRecorder::odometry(double time, const core::Pose2& odom, const core::Twist2& v) {
  carmen().odometry(time, odom, v);
}

void SensorRecorder::laser(const core::LidarScan& scan, const core::Pose2& laser_in_base,
                           const core::Pose2& truth) {
  carmen().laser(scan, laser_in_base, truth);
  // CARMEN has no per-beam times; de-skewing consumers read them here. Beam i was measured at
  // t + first + i * (last - first) / (beams - 1).
  std::FILE* f =
      open(beam_times_, "laser_beam_times.csv", "t,beams,first_offset_s,last_offset_s\n");
  const double first = scan.beam_time.empty() ? 0.0 : scan.beam_time.front();
  const double last = scan.beam_time.empty() ? 0.0 : scan.beam_time.back();
  failed_ |=
      std::fprintf(f, "%.6f,%zu,%.9f,%.9f\n", scan.time, scan.ranges.size(), first, last) < 0;
}

void SensorRecorder::imu(const core::ImuSample& s) {
  std::FILE* f = open(imu_, "imu.csv", "t,ax,ay,az,gx,gy,gz\n");
  failed_ |= std::fprintf(f, "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", s.time, s.accel.x(),
                          s.accel.y(), s.accel.z(), s.gyro.x(), s.gyro.y(), s.gyro.z()) < 0;
}

void SensorRecorder::encoders(const core::WheelEncoderSample& s) {
  std::FILE* f = open(encoders_, "encoders.csv", "t,front_left,front_right,rear_left,rear_right\n");
  failed_ |=
      std::fprintf(f, "%.6f,%lld,%lld,%lld,%lld\n", s.time, static_cast<long long>(s.ticks[0]),
                   static_cast<long long>(s.ticks[1]), static_cast<long long>(s.ticks[2]),
                   static_cast<long long>(s.ticks[3])) < 0;
}

void SensorRecorder::totalStation(const core::TotalStationObservation& o) {
  std::FILE* f = open(total_station_, "total_station.csv", "t,target,hz_rad,v_rad,slope_m,x,y,z\n");
  failed_ |= std::fprintf(f, "%.6f,%s,%.10f,%.10f,%.6f,%.6f,%.6f,%.6f\n", o.time, o.target.c_str(),
                          o.horizontal_angle, o.vertical_angle, o.slope_distance, o.position.x(),
                          o.position.y(), o.position.z()) < 0;
}

void SensorRecorder::lidar3d(const core::PointCloud& cloud) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06lld.pcd", lidar3d_count_);
  if (lidar3d_count_ == 0) std::filesystem::create_directories(dir_ + "/lidar3d");
  core::writeFileAtomically(dir_ + "/lidar3d/" + name, core::encodePcd(cloud));
  std::FILE* f = open(lidar3d_index_, "lidar3d.csv", "t,file,points\n");
  failed_ |= std::fprintf(f, "%.6f,lidar3d/%s,%zu\n", cloud.time, name, cloud.points.size()) < 0;
  ++lidar3d_count_;
}

void SensorRecorder::rgbd(const core::RgbdFrame& frame) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06lld.png", rgbd_count_);
  if (rgbd_count_ == 0) {
    std::filesystem::create_directories(dir_ + "/depth");
    if (!frame.rgb.empty()) std::filesystem::create_directories(dir_ + "/rgb");
  }
  const core::CameraIntrinsics& k = frame.intrinsics;
  core::writeFileAtomically(dir_ + "/depth/" + name,
                            core::encodePngGray16(k.width, k.height, frame.depth));
  // A depth-only camera (color: false) leaves the rgb column empty.
  const std::string rgb = frame.rgb.empty() ? "" : "rgb/" + std::string(name);
  if (!frame.rgb.empty()) {
    core::writeFileAtomically(dir_ + "/" + rgb, core::encodePngRgb8(k.width, k.height, frame.rgb));
  }
  std::FILE* f = open(rgbd_index_, "rgbd.csv", "t,depth,rgb,width,height,fx,fy,cx,cy\n");
  failed_ |= std::fprintf(f, "%.6f,depth/%s,%s,%d,%d,%.6f,%.6f,%.6f,%.6f\n", frame.time, name,
                          rgb.c_str(), k.width, k.height, k.fx, k.fy, k.cx, k.cy) < 0;
  ++rgbd_count_;
}

void SensorRecorder::close() {
  if (carmen_) carmen_->flush();
  for (auto* file :
       {&clf_, &beam_times_, &imu_, &encoders_, &total_station_, &lidar3d_index_, &rgbd_index_}) {
    if (*file) failed_ |= std::fclose(file->release()) != 0;
  }
  if (failed_) throw core::IoError("cannot write the sensor recording in " + dir_);
}

}  // namespace slamsim::harness
