#include "slam_core/mapping/ScanArchive.h"

#include <cmath>
#include <stdexcept>

namespace slamsim::core {

void ScanArchive::add(const LidarScan& scan, const Pose2& laser_in_base,
                      const std::optional<Twist2>& base_velocity) {
  Entry entry;
  entry.laser_in_base = laser_in_base;
  entry.angle_min = scan.angle_min;
  entry.angle_increment = scan.angle_increment;
  entry.ranges.reserve(scan.ranges.size());
  const bool deskew = base_velocity && scan.beam_time.size() == scan.ranges.size();
  if (deskew) entry.angle_offsets.reserve(scan.ranges.size());
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const double nominal = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    double angle = nominal;
    double range = scan.ranges[i];
    if (deskew && scan.beam_time[i] != 0.0) {
      // The sensor's motion from beam 0 to beam i, seen from the sensor: L^-1 B(tau) L.
      const double tau = scan.beam_time[i];
      const Pose2 sensor_motion = sensorMotion(*base_velocity, tau, laser_in_base);
      if (std::isfinite(range)) {
        const Pose2 end =
            sensor_motion.compose({range * std::cos(angle), range * std::sin(angle), 0.0});
        angle = std::atan2(end.y, end.x);
        range = std::hypot(end.x, end.y);
      } else {
        angle += sensor_motion.yaw;
      }
    }
    if (deskew) entry.angle_offsets.push_back(static_cast<float>(normalizeAngle(angle - nominal)));
    entry.ranges.push_back(static_cast<float>(range));
  }
  scans_.push_back(std::move(entry));
}

OccupancyRaster ScanArchive::render(const std::vector<Pose2>& base_poses,
                                    const OccupancyGrid::Settings& settings) const {
  if (base_poses.size() != scans_.size()) {
    throw std::invalid_argument("ScanArchive::render: one pose per archived scan expected");
  }
  OccupancyGrid grid(settings);
  for (size_t i = 0; i < scans_.size(); ++i) {
    const Entry& e = scans_[i];
    const Pose2 sensor = base_poses[i].compose(e.laser_in_base);
    for (size_t b = 0; b < e.ranges.size(); ++b) {
      double angle = e.angle_min + static_cast<double>(b) * e.angle_increment;
      if (!e.angle_offsets.empty()) angle += e.angle_offsets[b];
      grid.insertRay(sensor, angle, e.ranges[b]);
    }
  }
  return grid.toRaster();
}

}  // namespace slamsim::core
