#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "harness/faults/FaultInjector.h"
#include "harness/recording/SensorRecorder.h"
#include "harness/recording/SlamInputSink.h"
#include "sensors_sim/RayCaster.h"
#include "sim/RobotDescription.h"
#include "sim/Scene.h"
#include "slam_core/geometry/Pose2.h"
#include "slam_core/messages/SlamMessage.h"

namespace slamsim::harness {

// What a sensor's registry entry sees of a scenario run when it takes part in it: the scene
// and the seed to build the sensor from, the lockstep clock to register its observer with, the
// recorder, and the run's own use of the measurements (wheel odometry, SLAM, scoring).
class SensorWiring {
 public:
  virtual ~SensorWiring() = default;

  virtual sim::Scene& scene() = 0;
  // The run's one ray caster (`sensors.raycaster`); sensors take copies, which share it.
  virtual const sensors::RayCaster& rays() = 0;
  virtual std::uint64_t seed() const = 0;
  virtual double physicsRate() const = 0;
  // Registers an observer that runs at `rate` after each physics step (LockstepScheduler).
  virtual void observe(const std::string& name, double rate, std::function<void(double)> fn) = 0;
  // Counts one message of a stream in metrics.json's `sensors`; `value` replaces the count.
  virtual void count(const std::string& stream) = 0;
  virtual void setCount(const std::string& stream, std::int64_t value) = 0;
  // Runs `fn` once the simulation has ended (final counters).
  virtual void atEnd(std::function<void()> fn) = 0;
  // The sensor recording, or null when the run does not record.
  virtual SensorRecorder* recorder() = 0;
  // The scenario's sensor faults, applied to each measurement before it is recorded or used.
  virtual FaultInjector& faults() = 0;

  // The robot as the scenario builds it, and its start pose (wheel odometry integrates from
  // there).
  virtual const sim::RobotDescription& robot() const = 0;
  virtual core::Pose2 start() const = 0;

  // The run's use of the measurements, beyond recording them: the SLAM side. A message given
  // before the first step reaches it at once, untouched by transport faults (wheel odometry's
  // origin).
  virtual void startMessage(core::SlamMessage message) = 0;
  // A measurement became a message, complete at `sent`; it goes through the transport faults to
  // the SLAM side with its truth, as far as the run passes messages of its kind on.
  virtual void publish(core::SlamMessage message, const MessageTruth& truth, double sent) = 0;
  // A 2D scan's first beam was measured in this step (its ground truth is taken now).
  virtual void scanStarts() = 0;
  // A 2D scan, from its first beam at `start` to its last at `end`, completed in this step: its
  // truth, which is also kept for scoring whether or not the scan reaches the pipeline.
  virtual MessageTruth scanCompleted(double start, double end) = 0;
  // The true base pose of this step, in the plane and in 3D.
  virtual MessageTruth truthNow() const = 0;
};

}  // namespace slamsim::harness
