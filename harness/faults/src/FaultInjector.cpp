#include "harness/faults/FaultInjector.h"

#include <algorithm>
#include <cmath>

namespace slamsim::harness {

FaultInjector::FaultInjector(const FaultPlan& plan, std::uint64_t seed)
    : faults_(plan.faults),
      affected_(plan.faults.size(), 0),
      largest_jumps_(plan.faults.size()),
      odometry_(plan.faults.size()) {
  rngs_.reserve(faults_.size());
  for (const Fault& f : faults_) rngs_.emplace_back(seed, "fault/" + f.name);
}

std::vector<FaultInjector::Active> FaultInjector::active(std::initializer_list<FaultType> types,
                                                         double time) {
  std::vector<Active> out;
  for (size_t i = 0; i < faults_.size(); ++i) {
    const Fault& f = faults_[i];
    if (!f.activeAt(time)) continue;
    if (std::find(types.begin(), types.end(), f.type) == types.end()) continue;
    out.push_back({&f, &rngs_[i], &affected_[i]});
  }
  return out;
}

void FaultInjector::lidarScan(core::LidarScan& scan) {
  for (const Active& a : active({FaultType::kLidarBlackout}, scan.time)) {
    if (a.fault->sensor != "lidar2d") continue;
    std::fill(scan.ranges.begin(), scan.ranges.end(), core::LidarScan::kNoReturn);
    ++*a.affected;
  }
}

void FaultInjector::lidarCloud(core::PointCloud& cloud) {
  for (const Active& a : active({FaultType::kLidarBlackout}, cloud.time)) {
    if (a.fault->sensor != "lidar3d") continue;
    cloud.points.clear();
    ++*a.affected;
  }
}

void FaultInjector::imu(core::ImuSample& sample) {
  for (const Active& a : active({FaultType::kImuSpikes, FaultType::kImuSaturation}, sample.time)) {
    const Fault& f = *a.fault;
    if (f.type == FaultType::kImuSpikes) {
      if (!a.rng->bernoulli(f.probability)) continue;
      for (int axis = 0; axis < 3; ++axis) sample.gyro[axis] += f.gyro * randomSign(*a.rng);
      for (int axis = 0; axis < 3; ++axis) sample.accel[axis] += f.accel * randomSign(*a.rng);
      ++*a.affected;
    } else {
      const Eigen::Vector3d gyro = sample.gyro.cwiseMax(-f.gyro_limit).cwiseMin(f.gyro_limit);
      const Eigen::Vector3d accel = sample.accel.cwiseMax(-f.accel_limit).cwiseMin(f.accel_limit);
      if (gyro != sample.gyro || accel != sample.accel) ++*a.affected;
      sample.gyro = gyro;
      sample.accel = accel;
    }
  }
}

void FaultInjector::encoders(core::WheelEncoderSample& sample) {
  if (!have_encoders_) {
    have_encoders_ = true;
    last_true_ticks_ = sample.ticks;
    for (int w = 0; w < 4; ++w) reported_ticks_[w] = static_cast<double>(sample.ticks[w]);
  }
  std::array<double, 4> gain{1.0, 1.0, 1.0, 1.0};
  for (const Active& a : active({FaultType::kEncoderSlip, FaultType::kEncoderStuck}, sample.time)) {
    const Fault& f = *a.fault;
    const double factor = f.type == FaultType::kEncoderStuck ? 0.0 : 1.0 + f.slip;
    for (int w = 0; w < 4; ++w) {
      if (f.wheel == FaultWheel::kAll || static_cast<int>(f.wheel) == w) gain[w] *= factor;
    }
    ++*a.affected;
  }
  for (int w = 0; w < 4; ++w) {
    const std::int64_t true_ticks = sample.ticks[w];
    reported_ticks_[w] += gain[w] * static_cast<double>(true_ticks - last_true_ticks_[w]);
    last_true_ticks_[w] = true_ticks;
    sample.ticks[w] = std::llround(reported_ticks_[w]);
  }
}

bool FaultInjector::totalStation(core::TotalStationObservation& o, const Eigen::Vector3d& station) {
  const bool prism = o.target == "prism";
  for (const Active& a :
       active({FaultType::kTotalStationOcclusion, FaultType::kTotalStationOutliers}, o.time)) {
    const Fault& f = *a.fault;
    if (f.type == FaultType::kTotalStationOcclusion) {
      if (!prism) continue;
      ++*a.affected;
      return false;
    }
    if (!a.rng->bernoulli(f.probability)) continue;
    const double error = f.magnitude * randomSign(*a.rng);
    const Eigen::Vector3d line = o.position - station;
    const double distance = line.norm();
    if (distance <= 0.0) continue;
    o.slope_distance += error;
    o.position = station + line * ((distance + error) / distance);
    ++*a.affected;
  }
  return true;
}

void FaultInjector::odometry(core::OdometryReading& reading) {
  std::vector<bool> changed(faults_.size(), false);
  for (size_t i = 0; i < faults_.size(); ++i) {
    if (faults_[i].type == FaultType::kOdometryStall) changed[i] = stall(i, reading);
    if (faults_[i].type == FaultType::kOdometrySpike) changed[i] = spike(i, reading);
  }
  noteJumps(changed, reading);
  last_odometry_ = reading;
}

// A stall that begins in the interval runs its `messages` readings and its release, even past
// `end`: the accumulated motion always arrives. The first reading of a stream has nothing to
// repeat, and the release never begins a stall, so every stall ends in one jump.
bool FaultInjector::stall(size_t i, core::OdometryReading& reading) {
  const Fault& f = faults_[i];
  OdometryState& s = odometry_[i];
  if (s.frozen_left == 0 && s.release_due) {
    s.release_due = false;
    return false;
  }
  if (s.frozen_left == 0) {
    if (!f.activeAt(reading.time) || !last_odometry_ || !rngs_[i].bernoulli(f.probability)) {
      return false;
    }
    s.frozen_left = f.messages;
  }
  reading.pose = last_odometry_->pose;
  reading.velocity = last_odometry_->velocity;
  --s.frozen_left;
  s.release_due = s.frozen_left == 0;
  return true;
}

// The offset is drawn in the robot's frame: a random direction for the translation, a random
// sign for the rotation. Spikes stay isolated: the reading after one is never spiked.
bool FaultInjector::spike(size_t i, core::OdometryReading& reading) {
  const Fault& f = faults_[i];
  OdometryState& s = odometry_[i];
  if (s.spiked) {
    s.spiked = false;
    return false;
  }
  if (!f.activeAt(reading.time) || !rngs_[i].bernoulli(f.probability)) return false;
  const double direction = 2.0 * M_PI * rngs_[i].uniform();
  const core::Pose2 offset{f.translation * std::cos(direction), f.translation * std::sin(direction),
                           f.rotation * randomSign(rngs_[i])};
  reading.pose = reading.pose.compose(offset);
  s.spiked = true;
  return true;
}

// The steps of the stream where a fault begins or stops changing readings: a stall's release,
// the steps into and out of a spike.
void FaultInjector::noteJumps(const std::vector<bool>& changed,
                              const core::OdometryReading& reading) {
  for (size_t i = 0; i < faults_.size(); ++i) {
    OdometryState& s = odometry_[i];
    if ((changed[i] || s.changed) && last_odometry_) {
      const core::Pose2 step = last_odometry_->pose.between(reading.pose);
      OdometryStep& largest = largest_jumps_[i];
      largest.translation = std::max(largest.translation, std::hypot(step.x, step.y));
      largest.rotation = std::max(largest.rotation, std::abs(step.yaw));
    }
    s.changed = changed[i];
    if (changed[i]) ++affected_[i];
  }
}

std::optional<double> FaultInjector::arrival(core::MessageKind stream, double time) {
  double when = time;
  for (const Active& a : active({FaultType::kDelay, FaultType::kDrop}, time)) {
    const Fault& f = *a.fault;
    if (f.stream != stream) continue;
    if (f.type == FaultType::kDrop) {
      if (!a.rng->bernoulli(f.probability)) continue;
      ++*a.affected;
      return std::nullopt;
    }
    when += f.delay + f.jitter * a.rng->uniform();
    ++*a.affected;
  }
  double& last = last_arrival_[static_cast<size_t>(stream)];
  when = std::max(when, last);
  last = when;
  return when;
}

}  // namespace slamsim::harness
