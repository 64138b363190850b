#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "harness/faults/FaultPlan.h"
#include "slam_core/messages/SlamMessage.h"
#include "slam_core/messages/WheelEncoderSample.h"
#include "slam_core/random/SeededRng.h"

namespace slamsim::harness {

// How far the reported odometry moved from one reading to the next.
struct OdometryStep {
  double translation = 0.0;  // m
  double rotation = 0.0;     // rad, absolute
};

// Applies a scenario's faults to measurements as the sensors produce them. Each fault draws
// from its own random stream, seeded from the scenario seed and the fault's name, so a fault
// is reproducible and adding one never changes another's draws (nor any sensor's noise).
// A fault acts on the messages stamped inside its interval.
class FaultInjector {
 public:
  FaultInjector(const FaultPlan& plan, std::uint64_t seed);

  // Sensor faults: change the measurement in place.
  void lidarScan(core::LidarScan& scan);
  void lidarCloud(core::PointCloud& cloud);
  void imu(core::ImuSample& sample);
  void encoders(core::WheelEncoderSample& sample);
  // False when the observation is lost; `station` is the instrument's position (an outlier
  // moves the point along the line of sight, as a wrong distance reading does).
  bool totalStation(core::TotalStationObservation& observation, const Eigen::Vector3d& station);
  // Odometry faults: change a wheel-odometry reading in place. Readings are cumulative poses, so
  // a stall sends the last reading again (pose and velocity, with the new stamp) and its release
  // is the true reading, the motion of the whole stall in one step; a spike moves one reading's
  // pose, and since the next reading is the true one again, the error does not accumulate (as a
  // corrupted message, not a corrupted count: slip and stuck wheels are the faults that stay).
  void odometry(core::OdometryReading& reading);

  // Transport faults: when a message stamped `time` reaches the pipeline, or nullopt when it
  // is lost. A stream stays in order (a late message holds back those behind it).
  std::optional<double> arrival(core::MessageKind stream, double time);

  // Messages each fault changed, delayed or lost, in plan order.
  const std::vector<std::int64_t>& affected() const { return affected_; }
  // The largest odometry step each fault made the stream take (a stall's release, the steps into
  // and out of a spike), in plan order; zero for the other faults.
  const std::vector<OdometryStep>& largestJumps() const { return largest_jumps_; }

 private:
  struct Active {
    const Fault* fault;
    core::SeededRng* rng;
    std::int64_t* affected;
  };
  // The faults of `types` active at `time`.
  std::vector<Active> active(std::initializer_list<FaultType> types, double time);
  double randomSign(core::SeededRng& rng) { return rng.uniform() < 0.5 ? -1.0 : 1.0; }

  // Where an odometry fault stands between readings.
  struct OdometryState {
    int frozen_left = 0;       // stall: readings still to freeze
    bool release_due = false;  // stall: the next reading is the truth, whatever the interval
    bool spiked = false;       // spike: the previous reading was spiked, so this one is not
    bool changed = false;      // the fault changed the previous reading
  };
  // Whether fault i changed the reading.
  bool stall(size_t i, core::OdometryReading& reading);
  bool spike(size_t i, core::OdometryReading& reading);
  void noteJumps(const std::vector<bool>& changed, const core::OdometryReading& reading);

  std::vector<Fault> faults_;
  std::vector<core::SeededRng> rngs_;
  std::vector<std::int64_t> affected_;
  std::vector<OdometryStep> largest_jumps_;

  // Encoder counts as reported: the true increments times each wheel's gain, accumulated.
  bool have_encoders_ = false;
  std::array<std::int64_t, 4> last_true_ticks_{};
  std::array<double, 4> reported_ticks_{};
  std::array<double, core::kMessageKindCount> last_arrival_ = filled(-1e300);

  // The odometry reading last sent (after its faults), which a stall repeats.
  std::optional<core::OdometryReading> last_odometry_;
  std::vector<OdometryState> odometry_;

  static std::array<double, core::kMessageKindCount> filled(double value) {
    std::array<double, core::kMessageKindCount> out;
    out.fill(value);
    return out;
  }
};

}  // namespace slamsim::harness
