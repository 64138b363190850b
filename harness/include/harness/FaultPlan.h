#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config/ConfigFields.h"

namespace slamsim::config {
class ConfigNode;
}

namespace slamsim::harness {

struct SensorsConfig;

// What goes wrong. Sensor faults change what a sensor measures (and so what is recorded);
// transport faults (delay, drop) change only when, or whether, a measurement reaches the SLAM
// pipeline, as a message bus between the sensors and the SLAM computer would.
enum class FaultType {
  kLidarBlackout,          // every beam of every scan returns nothing
  kImuSpikes,              // random samples carry a large spike on every axis
  kImuSaturation,          // rates and specific forces clip at the given limits
  kEncoderSlip,            // a wheel reports (1 + slip) times the rotation it made
  kEncoderStuck,           // a wheel's count stops; the ticks it missed stay missed
  kTotalStationOutliers,   // random observations are off by a gross distance error
  kTotalStationOcclusion,  // nothing reaches the prism: no prism observations
  kDelay,                  // a stream arrives late, by a fixed delay plus random jitter
  kDrop,                   // random messages of a stream are lost
};

// Streams a transport fault can act on: those the SLAM pipeline receives.
enum class FaultStream { kEncoders, kImu, kLidar2d };
enum class FaultWheel { kAll = -1, kFrontLeft = 0, kFrontRight = 1, kRearLeft = 2, kRearRight = 3 };
enum class FaultLidar { kLidar2d, kLidar3d };

// One entry of a scenario's `faults:` section, keyed by a name of the user's choosing
// (`faults.<name>.<key>`, so `--set` and sweeps reach each key). Active over [start, end) of
// simulated time; `settle` is the window after `end` whose error metrics.json reports as the
// recovery.
struct Fault {
  std::string name;
  FaultType type = FaultType::kLidarBlackout;
  double start = 0.0;    // s
  double end = 0.0;      // s
  double settle = 10.0;  // s

  FaultLidar lidar = FaultLidar::kLidar2d;     // lidar_blackout
  double probability = 0.0;                    // imu_spikes, total_station_outliers, drop
  double gyro = 0.0;                           // rad/s, imu_spikes
  double accel = 0.0;                          // m/s^2, imu_spikes
  double gyro_limit = 0.0;                     // rad/s, imu_saturation
  double accel_limit = 0.0;                    // m/s^2, imu_saturation
  FaultWheel wheel = FaultWheel::kAll;         // encoder_slip, encoder_stuck
  double slip = 0.0;                           // encoder_slip
  double magnitude = 0.0;                      // m, total_station_outliers
  FaultStream stream = FaultStream::kLidar2d;  // delay, drop
  double delay = 0.0;                          // s, delay
  double jitter = 0.0;                         // s, delay: uniform extra in [0, jitter]

  bool activeAt(double time) const { return time >= start && time < end; }
  bool isTransport() const { return type == FaultType::kDelay || type == FaultType::kDrop; }
  const char* typeName() const;

  // The keys after `type`, which decides which of them exist.
  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    f("start", start, Range::nonNegative());
    f("end", end, Range::positive());
    f("settle", settle, Range::nonNegative());
    switch (type) {
      case FaultType::kLidarBlackout:
        f.choice("sensor", lidar,
                 {{"lidar2d", FaultLidar::kLidar2d}, {"lidar3d", FaultLidar::kLidar3d}});
        break;
      case FaultType::kImuSpikes:
        f("probability", probability, Range::closed(0.0, 1.0));
        f("gyro", gyro, Range::closed(0.0, 1e3));
        f("accel", accel, Range::closed(0.0, 1e4));
        break;
      case FaultType::kImuSaturation:
        f("gyro_limit", gyro_limit, Range{0.0, 1e3, true, false});
        f("accel_limit", accel_limit, Range{0.0, 1e4, true, false});
        break;
      case FaultType::kEncoderSlip:
        wheelField(f);
        f("slip", slip, Range::closed(-1.0, 10.0));
        break;
      case FaultType::kEncoderStuck:
        wheelField(f);
        break;
      case FaultType::kTotalStationOutliers:
        f("probability", probability, Range::closed(0.0, 1.0));
        f("magnitude", magnitude, Range::closed(0.0, 1e3));
        break;
      case FaultType::kTotalStationOcclusion:
        break;
      case FaultType::kDelay:
        streamField(f);
        f("delay", delay, Range::closed(0.0, 60.0));
        f("jitter", jitter, Range::closed(0.0, 60.0));
        break;
      case FaultType::kDrop:
        streamField(f);
        f("probability", probability, Range::closed(0.0, 1.0));
        break;
    }
  }

 private:
  template <class Fields>
  void wheelField(Fields& f) {
    f.choice("wheel", wheel,
             {{"all", FaultWheel::kAll},
              {"front_left", FaultWheel::kFrontLeft},
              {"front_right", FaultWheel::kFrontRight},
              {"rear_left", FaultWheel::kRearLeft},
              {"rear_right", FaultWheel::kRearRight}});
  }
  template <class Fields>
  void streamField(Fields& f) {
    f.choice("stream", stream,
             {{"encoders", FaultStream::kEncoders},
              {"imu", FaultStream::kImu},
              {"lidar2d", FaultStream::kLidar2d}});
  }
};

// The `faults:` section: every fault in file order.
struct FaultPlan {
  std::vector<Fault> faults;

  bool empty() const { return faults.empty(); }
  bool hasTransportFaults() const;
  // run.json's echo: {name: {type, keys...}}; reading it back gives the same plan.
  nlohmann::ordered_json toJson() const;
};

// Reads and validates `faults:`: each fault's type and keys, its interval inside the run's
// `duration`, and that the sensor it acts on is enabled. Throws config::ConfigError.
FaultPlan readFaultPlan(const config::ConfigNode& section, double duration,
                        const SensorsConfig& sensors);

}  // namespace slamsim::harness
