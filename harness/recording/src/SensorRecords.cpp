#include "harness/recording/SensorRecords.h"

#include "slam_core/io/FormatRow.h"
#include "slam_core/io/PcdFile.h"
#include "slam_core/io/PngImage.h"

namespace slamsim::harness {

using core::formatRow;

void recordLaser(SensorRecorder& recorder, const core::LidarScan& scan,
                 const core::Pose2& laser_in_base, const core::Pose2& truth) {
  recorder.carmen().laser(scan, laser_in_base, truth);
  // CARMEN has no per-beam times; de-skewing consumers read them here. Beam i was measured at
  // t + first + i * (last - first) / (beams - 1).
  const double first = scan.beam_time.empty() ? 0.0 : scan.beam_time.front();
  const double last = scan.beam_time.empty() ? 0.0 : scan.beam_time.back();
  recorder.appendLine("laser_beam_times.csv", "t,beams,first_offset_s,last_offset_s\n",
                      formatRow("%.6f,%zu,%.9f,%.9f", scan.time, scan.ranges.size(), first, last));
}

void recordImu(SensorRecorder& recorder, const core::ImuSample& s) {
  recorder.appendLine("imu.csv", "t,ax,ay,az,gx,gy,gz\n",
                      formatRow("%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", s.time, s.accel.x(),
                                s.accel.y(), s.accel.z(), s.gyro.x(), s.gyro.y(), s.gyro.z()));
}

void recordEncoders(SensorRecorder& recorder, const core::WheelEncoderSample& s) {
  recorder.appendLine(
      "encoders.csv", "t,front_left,front_right,rear_left,rear_right\n",
      formatRow("%.6f,%lld,%lld,%lld,%lld", s.time, static_cast<long long>(s.ticks[0]),
                static_cast<long long>(s.ticks[1]), static_cast<long long>(s.ticks[2]),
                static_cast<long long>(s.ticks[3])));
}

void recordTotalStation(SensorRecorder& recorder, const core::TotalStationObservation& o) {
  recorder.appendLine("total_station.csv", "t,target,hz_rad,v_rad,slope_m,x,y,z\n",
                      formatRow("%.6f,%s,%.10f,%.10f,%.6f,%.6f,%.6f,%.6f", o.time, o.target.c_str(),
                                o.horizontal_angle, o.vertical_angle, o.slope_distance,
                                o.position.x(), o.position.y(), o.position.z()));
}

void recordLidar3d(SensorRecorder& recorder, const core::PointCloud& cloud) {
  const std::string file = formatRow("lidar3d/%06lld.pcd", recorder.nextIndex("lidar3d"));
  recorder.writeFile(file, core::encodePcd(cloud));
  recorder.appendLine("lidar3d.csv", "t,file,points\n",
                      formatRow("%.6f,%s,%zu", cloud.time, file.c_str(), cloud.points.size()));
}

void recordRgbd(SensorRecorder& recorder, const core::RgbdFrame& frame) {
  const std::string name = formatRow("%06lld.png", recorder.nextIndex("rgbd"));
  const core::CameraIntrinsics& k = frame.intrinsics;
  recorder.writeFile("depth/" + name, core::encodePngGray16(k.width, k.height, frame.depth));
  // A depth-only camera (color: false) leaves the rgb column empty.
  const std::string rgb = frame.rgb.empty() ? "" : "rgb/" + name;
  if (!frame.rgb.empty()) {
    recorder.writeFile(rgb, core::encodePngRgb8(k.width, k.height, frame.rgb));
  }
  recorder.appendLine(
      "rgbd.csv", "t,depth,rgb,width,height,fx,fy,cx,cy\n",
      formatRow("%.6f,depth/%s,%s,%d,%d,%.6f,%.6f,%.6f,%.6f", frame.time, name.c_str(), rgb.c_str(),
                k.width, k.height, k.fx, k.fy, k.cx, k.cy));
}

}  // namespace slamsim::harness
