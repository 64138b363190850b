#pragma once

#include <string>
#include <vector>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/messages/LidarScan.h"

namespace slamsim::core {

// One message of a CARMEN log, in file order. File order is the true order: Intel's
// ipc_timestamps go backwards up to 0.9 s in places, so `time` keeps the original stamp (the
// key of the ground-truth relations) and `monotonic_time` is the running maximum that filters
// can integrate with.
struct CarmenMessage {
  enum class Kind { kOdometry, kLaser, kTruePos };
  Kind kind = Kind::kOdometry;
  double time = 0.0;            // ipc_timestamp as written
  double monotonic_time = 0.0;  // never decreases along the file
  Pose2 odometry;               // robot odometry pose (all kinds)
  Twist2 velocity;              // ODOM tv/rv, ROBOTLASER1 tv/rv (vx = tv)
  Pose2 laser;                  // laser pose (laser messages)
  Pose2 truth;                  // TRUEPOS only
  LidarScan scan;               // laser messages; no-return beams are +inf
  int line = 0;
};

struct CarmenLog {
  std::vector<CarmenMessage> messages;
  double no_return_range = 0.0;  // the value that was read as "no return" (0 if none found)
  int lasers = 0;
  int odometry = 0;
};

// Reads ODOM, FLASER, ROBOTLASER1 and TRUEPOS lines from a .clf file, or a .clf.bz2 through
// libbz2 directly; other lines are skipped. FLASER carries no angles: 180 beams are 1-degree
// steps from -90 degrees, 181 and 361 beams span [-90, 90] degrees inclusive. The no-return
// value is found from the data itself (the largest reading, when at least 0.1 % of readings
// equal it exactly: 81.9 m in Intel, 50 m in ACES); zero and negative readings are no return
// too. Throws IoError naming file and line on malformed input.
CarmenLog readCarmenLog(const std::string& path);
CarmenLog parseCarmenLog(const std::string& text, const std::string& source_name);

}  // namespace slamsim::core
