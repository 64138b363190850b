#pragma once

#include <deque>
#include <optional>

#include "slam_core/messages/OdometryReading.h"

namespace slamsim::core {

// The recent wheel-odometry readings, for pipelines that look up the odometry at a scan's
// stamp. Readings arrive in time order; those older than `horizon` seconds before the newest
// are dropped (a scan never reaches that far back).
class OdometryBuffer {
 public:
  explicit OdometryBuffer(double horizon = 2.0) : horizon_(horizon) {}

  void add(const OdometryReading& reading);
  // The newest reading taken at or before `time` (1 ns tolerance: the simulator's sample
  // clocks and its scan stamps are computed differently); nullopt before the first.
  std::optional<OdometryReading> atOrBefore(double time) const;
  std::optional<OdometryReading> latest() const;

 private:
  double horizon_;
  std::deque<OdometryReading> readings_;
};

}  // namespace slamsim::core
