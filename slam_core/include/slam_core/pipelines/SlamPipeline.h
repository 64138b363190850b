#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "slam_core/geometry/Pose2.h"
#include "slam_core/geometry/StampedPose3.h"
#include "slam_core/mapping/OccupancyRaster.h"
#include "slam_core/messages/SlamMessage.h"
#include "slam_core/odometry/OdometryModel.h"

namespace slamsim::core {

// A base pose in the pipeline's map frame at `time`.
struct PoseEstimate {
  double time = 0.0;
  Pose2 pose;
};

// The messages a pipeline takes in: the kinds it cannot work without, and the kinds it also
// uses when a run offers them. Runners hand a pipeline these kinds only.
struct PipelineInputs {
  MessageKinds required;
  MessageKinds optional;

  MessageKinds used() const { return required | optional; }
  // The pipeline estimates in 3D (it works on 3D scans).
  bool in3d() const { return required.contains(MessageKind::kLidar3d); }
};

// One figure a pipeline reports in metrics.json. Timing counters measure the wall clock, so they
// go into metrics.json's non-deterministic "timing" object.
struct PipelineCounter {
  std::string name;
  double value = 0.0;
  bool timing = false;
};

// A loop closure a pipeline accepted: the base pose at scan `to_scan` seen from the base pose
// at scan `from_scan` (indexes count the scans the pipeline was given, from 0).
struct LoopClosure {
  size_t from_scan = 0;
  size_t to_scan = 0;
  Pose2 relative;
};

// A file a pipeline adds to a run's outputs (e.g. graph.g2o), written by the runner.
struct PipelineFile {
  std::string name;
  std::string content;
};

// What a message gave online: a 2D scan's estimate, a 3D scan's, or nothing.
using OnlineEstimate = std::variant<std::monostate, PoseEstimate, StampedPose3>;

// A pipeline's handler of one kind of message. SlamPipeline has one for each alternative of
// SlamMessage, generated from the variant's list, so a new kind of message adds no method here.
template <class Message>
class MessageConsumer {
 public:
  virtual ~MessageConsumer() = default;

 protected:
  // Runners hand a pipeline only the kinds its registry entry lists (PipelineInputs), so this
  // default, for kinds a pipeline does not take, is not reached in a run.
  virtual OnlineEstimate consume(const Message& message) {
    (void)message;
    return {};
  }
};

template <class Variant>
class MessageConsumers;
template <class... Message>
class MessageConsumers<std::variant<Message...>> : public MessageConsumer<Message>... {
 protected:
  using MessageConsumer<Message>::consume...;
};

// A SLAM pipeline: messages go in, in time order; the runners (scenario, dataset) only feed
// messages and ask the questions below, so none of them knows a pipeline by name.
//
// A pipeline overrides `consume` for each kind it takes: a complete 2D scan (ScanMessage)
// returns the online PoseEstimate, what a robot acting on the pipeline would use at this scan;
// a complete 3D scan (CloudMessage) the online StampedPose3; the other kinds nothing.
//
// Frames: the map frame's origin is the `origin` pose the pipeline was created with (the
// scenario's start pose, or a log's first odometry pose), so estimates compare directly with
// the ground truth of the same run.
class SlamPipeline : public MessageConsumers<SlamMessage> {
 public:
  ~SlamPipeline() override = default;

  // Hands the message to this pipeline's consumer of its kind.
  OnlineEstimate add(const SlamMessage& message);
  // The same for one scan, with its online estimate; a logic error for a pipeline that does
  // not take that kind of scan.
  PoseEstimate addScan(const LidarScan& scan, const Pose2& laser_in_base);
  StampedPose3 addCloud(const PointCloud& cloud, const Eigen::Isometry3d& sensor_in_base);

  // The base's true 3D pose at the start, for pipelines that estimate in 3D: the map frame's
  // origin is its planar part (the origin the pipeline was created with) at this height and
  // attitude. Given before the first message.
  virtual void setStart3d(const Eigen::Isometry3d& base_at_start) { (void)base_at_start; }
  // How the robot's base moves, when the run knows the robot (a simulated one); a recorded log
  // does not say. Given before the first message, to pipelines whose odometry model depends on
  // the base.
  virtual void setDrive(DriveKind drive) { (void)drive; }
  // After the last message: a back end's final optimisation.
  virtual void finish() {}

  // The whole trajectory as the pipeline now believes it: one pose per scan given, in order.
  // A back end may have revised poses since it returned them online.
  virtual std::vector<PoseEstimate> trajectory() const = 0;
  // The same in 3D: a pipeline that estimates in the plane gives its poses at z = 0.
  virtual std::vector<StampedPose3> trajectory3d() const;
  // The occupancy map rendered from trajectory(); an empty raster when the pipeline makes a
  // 3D map only.
  virtual OccupancyRaster map() const = 0;
  // The 3D map's points in the map frame (written as map.pcd); none for a 2D pipeline.
  virtual std::vector<Eigen::Vector3f> mapCloud() const { return {}; }
  virtual std::vector<PipelineCounter> counters() const { return {}; }
  virtual std::vector<PipelineFile> files() const { return {}; }
  // The loop closures it accepted (none for a front end), for labelling against ground truth.
  virtual std::vector<LoopClosure> loopClosures() const { return {}; }
  // A particle filter's particles now, for a live view; none for other pipelines.
  virtual std::vector<Pose2> particlePoses() const { return {}; }
};

}  // namespace slamsim::core
