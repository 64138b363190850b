#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "config/ConfigNode.h"
#include "slam_core/graph/PoseGraph2d.h"
#include "slam_core/mapping/ScanArchive.h"
#include "slam_core/odometry/OdometryBuffer.h"
#include "slam_core/pipelines/LidarOdometry.h"
#include "slam_core/pipelines/SlamPipeline.h"
#include "slam_core/scan_matching/BranchAndBoundMatcher.h"
#include "slam_core/scan_matching/LocalMap2d.h"

namespace slamsim::core {

// Loop-closure search of the graph pipeline (slam.loop_closure). `threshold` and
// `search_radius` are the two parameters the loop-closure research studies.
struct LoopClosureSettings {
  double threshold = 0.55;          // minimum branch-and-bound score (mean point likelihood)
  double search_radius = 6.0;       // m, submaps whose centre is this near the estimate are tried
  double radius_growth = 0.05;      // m of radius added per m travelled since the last closure
  double linear_window = 1.0;       // m, half-width of the translation search
  double angular_window = 0.3;      // rad, half-width of the rotation search
  double window_growth = 0.03;      // m (and rad) added per m travelled since the last closure
  double max_linear_window = 4.0;   // m
  double max_angular_window = 1.2;  // rad
  double max_range = 15.0;          // m, scan points farther away are left out of the search
  int every_keyframes = 1;          // a search at every n-th keyframe
  int max_candidates = 3;           // nearest submaps tried per search
  int min_keyframe_gap = 40;        // submaps this recent are the front end's, not loops
  double max_refinement = 0.3;      // m, ICP may move the search's pose by at most this
  double sigma_translation = 0.05;  // m, a closure's measurement noise
  double sigma_rotation = 0.01;     // rad
  std::string loss = "cauchy";      // robust loss on closures only: cauchy | huber
  double loss_scale = 2.7955;       // in sigmas (the 95 % chi-square bound of 3 dof)

  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    f("threshold", threshold, Range::closed(0.0, 1.0));
    f("search_radius", search_radius, Range::positive());
    f("radius_growth", radius_growth, Range::nonNegative());
    f("linear_window", linear_window, Range::positive());
    f("angular_window", angular_window, Range::closed(0.0, M_PI));
    f("window_growth", window_growth, Range::nonNegative());
    f("max_linear_window", max_linear_window, Range::positive());
    f("max_angular_window", max_angular_window, Range::closed(0.0, M_PI));
    f("max_range", max_range, Range::positive());
    f("every_keyframes", every_keyframes, Range::closed(1, 1000));
    f("max_candidates", max_candidates, Range::closed(1, 100));
    f("min_keyframe_gap", min_keyframe_gap, Range::closed(1, 100000));
    f("max_refinement", max_refinement, Range::positive());
    f("sigma_translation", sigma_translation, Range::positive());
    f("sigma_rotation", sigma_rotation, Range::positive());
    f("loss", loss, std::vector<std::string>{"cauchy", "huber"});
    f("loss_scale", loss_scale, Range::positive());
  }
};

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
//   Loop closure: at a keyframe, finished submaps near the estimate (within search_radius,
//   grown with the distance since the last closure) are searched by branch-and-bound
//   correlative matching (no good guess needed), the best pose is refined by ICP against the
//   submap's points, and a closure scoring at least `threshold` becomes a graph edge.
//   Back end: the SE(2) pose graph on Ceres (PoseGraph2d), a robust loss on closures only,
//   optimised every few keyframes while closures wait and once at the end.
// Online poses are the front end's corrected by the last optimisation; the final trajectory
// hangs each scan on its keyframe's optimised pose; the map is rendered from it.
class GraphSlamPipeline : public SlamPipeline {
 public:
  GraphSlamPipeline(const GraphSlamSettings& settings, const Pose2& origin);
  ~GraphSlamPipeline() override;

  void addOdometry(const OdometryReading& reading) override { odometry_.add(reading); }
  PoseEstimate addScan(const LidarScan& scan, const Pose2& laser_in_base) override;
  void finish() override;

  std::vector<PoseEstimate> trajectory() const override;
  OccupancyRaster map() const override;
  std::vector<PipelineCounter> counters() const override;
  std::vector<PipelineFile> files() const override;
  std::vector<LoopClosure> loopClosures() const override { return closures_; }

  const PoseGraph2d& graph() const { return graph_; }

 private:
  struct Keyframe {
    size_t scan = 0;  // index of its scan
    Pose2 front_end;  // the front end's pose of it (its local frame)
    Pose2 laser_in_base;
    std::vector<Eigen::Vector2d> points;  // sensor frame, for loop-closure search
  };
  struct Submap;

  bool isKeyframe(const Pose2& front_end_pose) const;
  void addKeyframe(const LidarScan& scan, const Pose2& front_end_pose, const Pose2& laser_in_base,
                   const std::optional<Twist2>& velocity);
  void addToSubmap(int keyframe);
  void searchLoopClosures(int keyframe);
  bool tryClosure(int keyframe, Submap& submap, double linear_window, double angular_window);
  // The submap's branch-and-bound grids, built on demand; only the most recently used few are
  // kept, so memory stays flat however long the run (the grids are a pure function of the
  // submap's points: rebuilding one gives the same matches).
  const BranchAndBoundMatcher& matcherOf(Submap& submap);
  void optimize();
  Pose2 globalPose(int keyframe) const { return graph_.vertex(keyframe); }
  Eigen::Matrix3d odometryInformation(const Pose2& step) const;
  // The closure's chi-square against the current estimates.
  double whitenedSquaredError(const PoseGraphEdge& edge) const;

  GraphSlamSettings settings_;
  LidarOdometry front_end_;
  OdometryBuffer odometry_;
  PoseGraph2d graph_;
  std::vector<Keyframe> keyframes_;
  std::vector<std::unique_ptr<Submap>> submaps_;
  std::uint64_t matcher_uses_ = 0;        // clock of matcherOf(), for least-recently-used eviction
  int matchers_built_ = 0;                // submaps whose grids exist now
  int matcher_builds_ = 0;                // grids built over the run (counter)
  std::vector<int> keyframe_of_scan_;     // the keyframe each scan hangs on
  std::vector<Pose2> front_end_of_scan_;  // the front end's pose of each scan
  std::vector<double> scan_times_;
  ScanArchive scans_;
  std::vector<LoopClosure> closures_;
  Pose2 correction_;  // global from front-end frame, from the last optimisation
  double travelled_ = 0.0;
  double travelled_at_closure_ = 0.0;
  int pending_closures_ = 0;
  double largest_pending_chi2_ = 0.0;
  int keyframes_since_optimization_ = 0;

  // Counters.
  int searches_ = 0;
  int candidates_found_ = 0;
  int refinements_rejected_ = 0;
  int optimizations_ = 0;
  int graduated_optimizations_ = 0;
  double optimization_seconds_ = 0.0;
  double search_seconds_ = 0.0;
  double last_optimization_seconds_ = 0.0;
  std::vector<LoopClosureResidual> last_residuals_;
};

}  // namespace slamsim::core
