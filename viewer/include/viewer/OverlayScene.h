#pragma once

#include <mujoco/mujoco.h>

#include <vector>

#include "harness/run/LiveRun.h"
#include "slam_core/geometry/Pose2.h"
#include "slam_core/mapping/OccupancyRaster.h"
#include "slam_core/pipelines/SlamPipeline.h"

namespace slamsim::viewer {

// Which overlays are drawn, each toggled by its number key.
struct OverlaySet {
  bool lidar2d = true;        // 1: beams and hit points of the last 2D scan
  bool lidar3d = true;        // 2: points of the last 3D scan
  bool truth = true;          // 3: ground-truth trajectory
  bool estimate = true;       // 4: the pipeline's trajectory
  bool map = true;            // 5: the occupancy grid, in a panel
  bool particles = true;      // 6: a particle filter's particles
  bool loop_closures = true;  // 7: loop-closure edges
  bool total_station = true;  // 8: the total station's line of sight to the prism
};

// What the pipeline shows of itself, asked for a few times a second rather than every frame
// (its map and trajectory take a copy).
struct PipelineSnapshot {
  std::vector<core::PoseEstimate> trajectory;
  std::vector<core::Pose2> particles;
  std::vector<core::LoopClosure> loop_closures;
  core::OccupancyRaster map;
  double time = -1.0;  // simulated time it was taken at
};
PipelineSnapshot snapshotPipeline(const core::SlamPipeline& pipeline, double time, bool with_map);

// Colours of the overlays, also what tests look for in a screenshot.
namespace overlay_colour {
constexpr float kLidarHit[4] = {1.0f, 0.05f, 0.05f, 1.0f};
constexpr float kLidarBeam[4] = {1.0f, 0.4f, 0.4f, 0.12f};
constexpr float kTruth[4] = {0.1f, 0.9f, 0.1f, 1.0f};
constexpr float kEstimate[4] = {1.0f, 0.6f, 0.0f, 1.0f};
constexpr float kParticle[4] = {0.9f, 0.1f, 0.9f, 1.0f};
constexpr float kLoopClosure[4] = {0.0f, 0.9f, 0.9f, 1.0f};
constexpr float kSightLine[4] = {1.0f, 1.0f, 0.0f, 1.0f};
}  // namespace overlay_colour

// Appends the enabled overlays to a scene that mjv_updateScene has just filled, as decor
// geoms, up to the scene's geom budget (the rest is left out, never overrun).
void addOverlays(const harness::LiveRun& run, const PipelineSnapshot& pipeline,
                 const OverlaySet& enabled, mjvScene& scene);

// The occupancy grid as RGB rows bottom to top (mjr_drawPixels' order), with the true pose
// in green and the estimate in orange; `size` is the panel's side in pixels.
std::vector<unsigned char> mapPanelPixels(const core::OccupancyRaster& map,
                                          const core::Pose2& truth,
                                          const std::optional<core::Pose2>& estimate, int size);

}  // namespace slamsim::viewer
