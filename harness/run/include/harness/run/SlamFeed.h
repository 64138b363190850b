#pragma once

#include <mujoco/mujoco.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "harness/recording/SlamInputSink.h"
#include "harness/results/RunResult.h"
#include "harness/run/ScanTruth.h"
#include "slam_core/pipelines/SlamPipeline.h"

namespace slamsim::harness {

// The world's surfaces as points, sampled within a box (the reference of 3D maps); throws
// std::invalid_argument when the world cannot be sampled there.
using SurfaceSampler = std::function<std::vector<Eigen::Vector3f>(const Eigen::AlignedBox3d&)>;

// The reference cloud 3D maps are scored against: the surfaces of a model's static geoms within
// `region`, sampled every 5 cm, so a map point on a true surface lies at most 3.5 cm from the
// nearest sample. The live run samples its scene, a replay the world alone: the same surfaces.
std::vector<Eigen::Vector3f> referenceSurfaces(const mjModel* model, const mjData* data,
                                               const Eigen::AlignedBox3d& region);

// The SLAM side of a run: hands each message to the pipeline (as far as it takes that kind),
// keeps the ground truth each estimate is scored against, and scores the pipeline's answers at
// the end. The same for a live run and for a replay of its recording, so that both give the
// same figures for the same messages. Every call is also written to `log` when there is one.
class SlamFeed : public SlamInputSink {
 public:
  // `pipeline` may be null (a run without SLAM that is recorded); it is handed the kinds of
  // `inputs` only. `log` may be null.
  SlamFeed(std::unique_ptr<core::SlamPipeline> pipeline, const core::PipelineInputs& inputs,
           SlamInputSink* log);

  void start3d(const Eigen::Isometry3d& base_at_start) override;
  void scanTruth(double start, const core::Pose2& at_start, double end,
                 const core::Pose2& at_end) override;
  void message(const core::SlamMessage& message, const MessageTruth& truth) override;

  // The pipeline's final answers into `result`, scored: trajectories against the truth of
  // their instants, the 2D map against `floorplan_yaml` (when the file exists), a 3D map
  // against the surfaces `sample` gives.
  void finish(RunResult& result, const std::string& floorplan_yaml, const SurfaceSampler& sample);

  const core::SlamPipeline* pipeline() const { return pipeline_.get(); }
  const std::vector<core::PoseEstimate>& online() const { return online_; }
  // Estimates paired with their truth (after finish), for the faults' before/during/after.
  const std::vector<core::PosePair>& finalPairs() const { return final_pairs_; }
  const std::vector<core::PosePair>& onlinePairs() const { return online_pairs_; }

 private:
  void keepOnline2d(const core::PoseEstimate& estimate, const MessageTruth& truth);
  void keepOnline3d(const core::StampedPose3& estimate, const MessageTruth& truth);
  void scoreTrajectory3d(RunResult& result) const;
  void scoreMapCloud(RunResult& result, const SurfaceSampler& sample) const;

  std::unique_ptr<core::SlamPipeline> pipeline_;
  core::PipelineInputs inputs_;
  SlamInputSink* log_;
  std::vector<core::PoseEstimate> online_;
  std::vector<core::StampedPose3> online3d_;
  std::vector<core::StampedPose3> truth3d_;
  ScanTruth truth_;
  std::vector<core::PosePair> final_pairs_;
  std::vector<core::PosePair> online_pairs_;
};

}  // namespace slamsim::harness
