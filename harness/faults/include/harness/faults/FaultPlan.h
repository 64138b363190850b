#pragma once

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "config/ConfigFields.h"
#include "slam_core/messages/SlamMessage.h"

namespace slamsim::config {
class ConfigNode;
}

namespace slamsim::harness {

// What goes wrong. Sensor faults change what a sensor measures (and so what is recorded);
// odometry faults change the wheel odometry a sensor sends (recorded too, as the odometry of a
// robot's log), not the ticks it is computed from; transport faults (delay, drop) change only
// when, or whether, a measurement reaches the SLAM pipeline, as a message bus between the
// sensors and the SLAM computer would.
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
  kOdometryStall,          // odometry readings repeat the last one sent, then jump to the truth
  kOdometrySpike,          // one odometry reading's pose is off; the next is the truth again
};

enum class FaultWheel { kAll = -1, kFrontLeft = 0, kFrontRight = 1, kRearLeft = 2, kRearRight = 3 };

// A sensor of the scenario as faults see it (from its SensorRegistry entry): a sensor fault
// names a sensor that takes faults of its type; a transport fault names a sensor whose
// readings reach the SLAM side as messages, and acts on that stream.
struct FaultTarget {
  std::string sensor;  // its key under `sensors:`
  bool enabled = false;
  std::vector<FaultType> faults;            // the sensor faults that act on it
  std::optional<core::MessageKind> stream;  // the SLAM messages it sends, when it sends any
};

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

  // The sensor it acts on: `sensor` of lidar_blackout, `stream` of delay, drop and the odometry
  // faults, and the one sensor that takes faults of its type otherwise. Transport faults act on
  // its messages, odometry faults on the odometry it sends.
  std::string sensor;
  core::MessageKind stream = core::MessageKind::kLidar2d;  // delay, drop, odometry faults
  double probability = 0.0;             // imu_spikes, total_station_outliers, drop, odometry faults
  double gyro = 0.0;                    // rad/s, imu_spikes
  double accel = 0.0;                   // m/s^2, imu_spikes
  double gyro_limit = 0.0;              // rad/s, imu_saturation
  double accel_limit = 0.0;             // m/s^2, imu_saturation
  FaultWheel wheel = FaultWheel::kAll;  // encoder_slip, encoder_stuck
  double slip = 0.0;                    // encoder_slip
  double magnitude = 0.0;               // m, total_station_outliers
  double delay = 0.0;                   // s, delay
  double jitter = 0.0;                  // s, delay: uniform extra in [0, jitter]
  int messages = 1;                     // odometry_stall: readings frozen per stall
  double translation = 0.0;             // m, odometry_spike
  double rotation = 0.0;                // rad, odometry_spike

  // The sensors `sensor` or `stream` may name (set by the reader, from the scenario's sensors).
  std::vector<std::string> sensor_choices;

  bool activeAt(double time) const { return time >= start && time < end; }
  bool isTransport() const { return type == FaultType::kDelay || type == FaultType::kDrop; }
  bool isOdometry() const {
    return type == FaultType::kOdometryStall || type == FaultType::kOdometrySpike;
  }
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
        f("sensor", sensor, sensor_choices);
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
        f("stream", sensor, sensor_choices);
        f("delay", delay, Range::closed(0.0, 60.0));
        f("jitter", jitter, Range::closed(0.0, 60.0));
        break;
      case FaultType::kDrop:
        f("stream", sensor, sensor_choices);
        f("probability", probability, Range::closed(0.0, 1.0));
        break;
      case FaultType::kOdometryStall:
        f("stream", sensor, sensor_choices);
        f("probability", probability, Range::closed(0.0, 1.0));
        f("messages", messages, Range::closed(1, 1e6));
        break;
      case FaultType::kOdometrySpike:
        f("stream", sensor, sensor_choices);
        f("probability", probability, Range::closed(0.0, 1.0));
        f("translation", translation, Range::closed(0.0, 1e3));
        // Beyond half a turn a rotation and its opposite look the same in the increments.
        f("rotation", rotation, Range::closed(0.0, M_PI));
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
// `duration`, and that the sensor it acts on (one of `targets`) is enabled. Throws
// config::ConfigError.
FaultPlan readFaultPlan(const config::ConfigNode& section, double duration,
                        const std::vector<FaultTarget>& targets);

}  // namespace slamsim::harness
