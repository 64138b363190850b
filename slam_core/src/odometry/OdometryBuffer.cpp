#include "slam_core/odometry/OdometryBuffer.h"

namespace slamsim::core {

void OdometryBuffer::add(const OdometryReading& reading) {
  readings_.push_back(reading);
  while (readings_.size() > 2 && readings_[1].time < reading.time - horizon_) {
    readings_.pop_front();
  }
}

std::optional<OdometryReading> OdometryBuffer::atOrBefore(double time) const {
  for (auto it = readings_.rbegin(); it != readings_.rend(); ++it) {
    if (it->time <= time + 1e-9) return *it;
  }
  return std::nullopt;
}

std::optional<OdometryReading> OdometryBuffer::latest() const {
  if (readings_.empty()) return std::nullopt;
  return readings_.back();
}

}  // namespace slamsim::core
