#pragma once

#include <optional>
#include <vector>

#include "config/ConfigNode.h"
#include "slam_core/graph/PoseGraph2d.h"
#include "slam_core/loop_closure/LoopClosureSearch.h"
#include "slam_core/loop_closure/LoopClosureSettings.h"
#include "slam_core/mapping/ScanArchive.h"
#include "slam_core/pipelines/OdometryBufferingPipeline.h"
#include "slam_core/scan_matching/LidarOdometry.h"

namespace slamsim::core {

struct GraphSlamSettings {
  LidarOdometrySettings front_end;
  double keyframe_distance = 0.2;  // m travelled before a scan becomes a keyframe
  double keyframe_angle = 0.15;    // rad turned, likewise
  int submap_keyframes = 25;       // keyframes per submap
  double submap_voxel = 0.05;      // m, submap point spacing
  int optimize_every = 10;         // keyframes between optimisations when closures wait
  // Front-end (odometry) edges: sigma = base + per_m * distance of the step.
  double odometry_sigma_translation = 0.01;  // m
  double odometry_sigma_translation_per_m = 0.02;
  double odometry_sigma_rotation = 0.002;  // rad
  double odometry_sigma_rotation_per_m = 0.01;
  LoopClosureSettings loop_closure;

  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    f.section("front_end", front_end);
    f("keyframe_distance", keyframe_distance, Range::positive());
    f("keyframe_angle", keyframe_angle, Range::positive());
    f("submap_keyframes", submap_keyframes, Range::closed(2, 10000));
    f("submap_voxel", submap_voxel, Range::closed(0.01, 1.0));
    f("optimize_every", optimize_every, Range::closed(1, 100000));
    f("odometry_sigma_translation", odometry_sigma_translation, Range::positive());
    f("odometry_sigma_translation_per_m", odometry_sigma_translation_per_m, Range::nonNegative());
    f("odometry_sigma_rotation", odometry_sigma_rotation, Range::positive());
    f("odometry_sigma_rotation_per_m", odometry_sigma_rotation_per_m, Range::nonNegative());
    f.section("loop_closure", loop_closure);
  }
};

// `graph`: pose-graph SLAM with loop closure.
//   Front end: scan-to-local-map ICP (LidarOdometry) gives every scan's pose; a scan becomes a
//   keyframe (a graph vertex) when the robot has moved enough, chained to the previous one by
//   the front end's relative pose. Keyframes are grouped into submaps.
//   Loop closure: at a keyframe, LoopClosureSearch tries the finished submaps near the
//   estimate (branch-and-bound matching in windows sized by each submap's uncertainty relative
//   to the keyframe along the graph, PathUncertainty; ICP verification); a closure it accepts
//   becomes a graph edge.
//   Back end: the SE(2) pose graph on Ceres (PoseGraph2d), a robust loss on closures only,
//   optimised every few keyframes while closures wait and once at the end.
// Online poses are the front end's corrected by the last optimisation; the final trajectory
// hangs each scan on its keyframe's optimised pose; the map is rendered from it.
class GraphSlamPipeline : public OdometryBufferingPipeline {
 public:
  GraphSlamPipeline(const GraphSlamSettings& settings, const Pose2& origin);
  ~GraphSlamPipeline() override;

  void finish() override;

  std::vector<PoseEstimate> trajectory() const override;
  OccupancyRaster map() const override;
  std::vector<PipelineCounter> counters() const override;
  std::vector<PipelineFile> files() const override;
  std::vector<LoopClosure> loopClosures() const override { return closures_; }

  const PoseGraph2d& graph() const { return graph_; }

 protected:
  OnlineEstimate consume(const ScanMessage& message) override;

 private:
  struct Keyframe {
    size_t scan = 0;  // index of its scan
    Pose2 front_end;  // the front end's pose of it (its local frame)
    Pose2 laser_in_base;
  };
  // The submap being filled: consecutive keyframes' points in the frame of its first keyframe
  // (the anchor); handed to the loop-closure search when full.
  struct OpenSubmap {
    int anchor = 0;
    std::vector<Eigen::Vector2d> points;
  };

  bool isKeyframe(const Pose2& front_end_pose) const;
  void addKeyframe(const LidarScan& scan, const Pose2& front_end_pose, const Pose2& laser_in_base,
                   const std::optional<Twist2>& velocity);
  void addToSubmap(int keyframe, const std::vector<Eigen::Vector2d>& points);
  void closeLoops(const LoopClosureQuery& query);
  void optimize();
  Pose2 globalPose(int keyframe) const { return graph_.vertex(keyframe); }
  Eigen::Matrix3d odometryInformation(const Pose2& step) const;
  // The closure's chi-square against the current estimates.
  double whitenedSquaredError(const PoseGraphEdge& edge) const;

  GraphSlamSettings settings_;
  LidarOdometry front_end_;
  PoseGraph2d graph_;
  std::vector<Keyframe> keyframes_;
  std::optional<OpenSubmap> open_submap_;
  LoopClosureSearch loop_closure_;
  std::vector<int> keyframe_of_scan_;     // the keyframe each scan hangs on
  std::vector<Pose2> front_end_of_scan_;  // the front end's pose of each scan
  std::vector<double> scan_times_;
  ScanArchive scans_;
  std::vector<LoopClosure> closures_;
  Pose2 correction_;  // global from front-end frame, from the last optimisation
  int pending_closures_ = 0;
  double largest_pending_chi2_ = 0.0;
  int keyframes_since_optimization_ = 0;

  // Counters.
  int optimizations_ = 0;
  int graduated_optimizations_ = 0;
  double optimization_seconds_ = 0.0;
  double last_optimization_seconds_ = 0.0;
  std::vector<LoopClosureResidual> last_residuals_;
};

}  // namespace slamsim::core
