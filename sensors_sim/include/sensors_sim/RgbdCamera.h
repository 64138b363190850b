#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "config/ConfigNode.h"
#include "sensors_sim/EglContext.h"
#include "sensors_sim/RayCaster.h"
#include "sim/Scene.h"
#include "slam_core/messages/RgbdFrame.h"
#include "slam_core/random/SeededRng.h"

namespace slamsim::sensors {

struct RgbdConfig {
  double rate = 30.0;
  int width = 640;
  int height = 480;
  std::string camera = "rgbd";  // MuJoCo camera of the robot MJCF
  double fovy_deg = 0.0;        // 0 = the camera's own fovy
  double range_min = 0.2;       // m; nearer or farther pixels read 0
  double range_max = 8.0;
  // Depth noise sigma = depth_sigma_a + depth_sigma_b * z^2 (structured-light / stereo-like;
  // b = 1.425e-3 per m is Khoshelham & Elberink's Kinect figure).
  double depth_sigma_a = 0.0;
  double depth_sigma_b = 0.0;
  double edge_threshold = 0.0;  // m; a jump to a neighbour larger than this (+1 % of z) is a hole
  double grazing_angle_deg = 0.0;  // surfaces seen more obliquely than this are holes; 0 = off
  double dropout = 0.0;            // probability a valid pixel is lost
  // false: depth only, by ray casting (no OpenGL); frames carry no RGB image.
  bool color = true;

  // The keys of `sensors.rgbd` (config/ConfigFields.h).
  template <class Fields>
  void fields(Fields& f) {
    using config::Range;
    f("rate", rate);  // in (0, physics rate], checked by validate()
    f("width", width, Range::closed(16, 4096));
    f("height", height, Range::closed(16, 4096));
    f("camera", camera);
    f("fovy_deg", fovy_deg, Range::closed(0.0, 170.0));
    f("range_min", range_min, Range::nonNegative());
    f("range_max", range_max, Range{0.0, 65.0, true, false});
    f("color", color);
    f.group("noise", [&](auto& noise) {
      noise("depth_sigma_a", depth_sigma_a, Range::nonNegative());
      noise("depth_sigma_b", depth_sigma_b, Range::nonNegative());
      noise("edge_threshold", edge_threshold, Range::nonNegative());
      noise("grazing_angle_deg", grazing_angle_deg, Range::closed(0.0, 90.0));
      noise("dropout", dropout, Range::closed(0.0, 1.0));
    });
  }
  // Checks across keys, and the rate against the physics rate `max_rate`, after fields().
  void validate(const config::ConfigNode& node, double max_rate) const;
};

// An RGB-D camera rendered offscreen by MuJoCo through a headless EGL context: metric z-depth
// from the depth buffer, then noise and holes, as uint16 millimetres; and the RGB image. With
// `color: false` the depth comes from one ray per pixel instead (the same z-depth without the
// depth buffer's quantisation), and no OpenGL context is made.
class RgbdCamera {
 public:
  // Casts depth rays with `rays` (a run's sensors share one) when `color` is false.
  RgbdCamera(const RgbdConfig& config, sim::Scene& scene, std::uint64_t seed, RayCaster rays);
  RgbdCamera(const RgbdConfig& config, sim::Scene& scene, std::uint64_t seed);
  ~RgbdCamera();
  RgbdCamera(const RgbdCamera&) = delete;
  RgbdCamera& operator=(const RgbdCamera&) = delete;

  core::RgbdFrame capture(double time);
  // Noise-free metric depth (m) of the last render, row 0 at the top, 0 where out of range.
  const std::vector<float>& trueDepth() const { return metric_; }
  const core::CameraIntrinsics& intrinsics() const { return intrinsics_; }
  // The OpenGL renderer's description, or the ray caster's when depth is cast.
  std::string backend() const;

 private:
  void render(double time);
  void castDepth();

  RgbdConfig config_;
  sim::Scene& scene_;
  RayCaster rays_;
  std::unique_ptr<EglContext> egl_;  // null without color
  core::SeededRng rng_;
  int camera_id_;
  core::CameraIntrinsics intrinsics_;
  mjvScene vscene_;
  mjvCamera vcamera_;
  mjvOption voption_;
  mjrContext context_;
  std::vector<std::uint8_t> rgb_flipped_;
  std::vector<float> depth_buffer_;
  std::vector<float> metric_;
  std::vector<Eigen::Vector3d> pixel_rays_;  // camera frame, unit forward component
  std::vector<Eigen::Vector3d> world_rays_;
  std::vector<double> ray_depth_;
};

}  // namespace slamsim::sensors
