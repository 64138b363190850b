#include "sensors_sim/RgbdCamera.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "config/ConfigNode.h"

namespace slamsim::sensors {

void RgbdConfig::validate(const config::ConfigNode& node, double max_rate) const {
  // The physics rate bounds the rate, which fields() cannot know: a rate given in the file is
  // checked here, with the message of any other range.
  node.getDouble("rate", rate, {0.0, max_rate, true, false});
  if (range_max <= range_min) node.fail("range_max", "must be greater than range_min");
}

RgbdCamera::RgbdCamera(const RgbdConfig& config, sim::Scene& scene, std::uint64_t seed)
    : RgbdCamera(config, scene, seed, RayCaster(scene.model(), scene.data())) {}

RgbdCamera::RgbdCamera(const RgbdConfig& config, sim::Scene& scene, std::uint64_t seed,
                       RayCaster rays)
    : config_(config), scene_(scene), rays_(std::move(rays)), rng_(seed, "rgbd") {
  mjModel* m = scene.model();
  camera_id_ = mj_name2id(m, mjOBJ_CAMERA, config.camera.c_str());
  if (camera_id_ < 0)
    throw sim::SimError("rgbd: robot model has no camera '" + config.camera + "'");
  if (config.fovy_deg > 0.0) m->cam_fovy[camera_id_] = config.fovy_deg;
  // MuJoCo 2.2.2 cameras have only a vertical field of view: square pixels, centred axis.
  const double fovy = m->cam_fovy[camera_id_] * M_PI / 180.0;
  intrinsics_.width = config.width;
  intrinsics_.height = config.height;
  intrinsics_.fy = 0.5 * config.height / std::tan(0.5 * fovy);
  intrinsics_.fx = intrinsics_.fy;
  intrinsics_.cx = 0.5 * config.width - 0.5;  // pixel centres at integer coordinates
  intrinsics_.cy = 0.5 * config.height - 0.5;
  metric_.resize(static_cast<size_t>(config.width) * config.height);
  mjv_defaultScene(&vscene_);
  mjr_defaultContext(&context_);
  if (!config.color) {
    // One ray per pixel centre in the camera frame (x right, y up, looking along -z), scaled
    // so the distance along it is the z-depth.
    for (int row = 0; row < config.height; ++row) {
      for (int col = 0; col < config.width; ++col) {
        pixel_rays_.emplace_back((col - intrinsics_.cx) / intrinsics_.fx,
                                 -(row - intrinsics_.cy) / intrinsics_.fy, -1.0);
      }
    }
    world_rays_.resize(pixel_rays_.size());
    return;
  }
  egl_ = std::make_unique<EglContext>();
  m->vis.global.offwidth = std::max(m->vis.global.offwidth, config.width);
  m->vis.global.offheight = std::max(m->vis.global.offheight, config.height);
  // No multisampling: resolving a multisampled depth buffer keeps one sample, which lies off
  // the pixel centre (3/8 px up in llvmpipe), so depth would not belong to the intrinsics' ray.
  m->vis.quality.offsamples = 0;
  mjv_defaultCamera(&vcamera_);
  mjv_defaultOption(&voption_);
  // The robot does not see itself, nor any site marker.
  voption_.geomgroup[sim::kRobotGeomGroup] = 0;
  for (int g = 0; g < mjNGROUP; ++g) voption_.sitegroup[g] = 0;
  vcamera_.type = mjCAMERA_FIXED;
  vcamera_.fixedcamid = camera_id_;
  mjv_makeScene(m, &vscene_, 4000);
  mjr_makeContext(m, &context_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN) {
    throw sim::SimError("rgbd: MuJoCo could not select its offscreen framebuffer");
  }
  rgb_flipped_.resize(static_cast<size_t>(config.width) * config.height * 3);
  depth_buffer_.resize(static_cast<size_t>(config.width) * config.height);
}

RgbdCamera::~RgbdCamera() {
  if (!egl_) return;
  // Its GL objects live in its own context, which a viewer's window may have displaced.
  try {
    egl_->makeCurrent();
  } catch (const std::exception&) {
    return;  // the context is gone; so are the objects in it
  }
  mjr_freeContext(&context_);
  mjv_freeScene(&vscene_);
}

std::string RgbdCamera::backend() const {
  if (egl_) return egl_->description();
  return rays_.backend() == RayCasterBackend::kEmbree ? "ray casting (Embree)"
                                                      : "ray casting (mj_ray)";
}

void RgbdCamera::castDepth() {
  const mjData* d = scene_.data();
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rotation(d->cam_xmat +
                                                                                9 * camera_id_);
  const Eigen::Vector3d origin = Eigen::Map<const Eigen::Vector3d>(d->cam_xpos + 3 * camera_id_);
  for (size_t i = 0; i < pixel_rays_.size(); ++i) world_rays_[i] = rotation * pixel_rays_[i];
  rays_.castAll(origin, world_rays_, ray_depth_);
  for (size_t i = 0; i < ray_depth_.size(); ++i) {
    const double z = ray_depth_[i];
    metric_[i] =
        (z < 0.0 || z < config_.range_min || z > config_.range_max) ? 0.0f : static_cast<float>(z);
  }
}

void RgbdCamera::render(double) {
  if (!egl_) {
    castDepth();
    return;
  }
  egl_->makeCurrent();  // a viewer's window may have taken the thread's context
  const mjModel* m = scene_.model();
  mjv_updateScene(m, scene_.data(), &voption_, nullptr, &vcamera_, mjCAT_ALL, &vscene_);
  const mjrRect viewport = {0, 0, config_.width, config_.height};
  mjr_render(viewport, &vscene_, &context_);
  mjr_readPixels(rgb_flipped_.data(), depth_buffer_.data(), viewport, &context_);
  // The depth buffer is non-linear in z; invert MuJoCo's projection (DESIGN.md).
  const double extent = m->stat.extent;
  const double znear = m->vis.map.znear * extent;
  const double zfar = m->vis.map.zfar * extent;
  const int w = config_.width;
  const int h = config_.height;
  for (int row = 0; row < h; ++row) {
    const int gl_row = h - 1 - row;  // OpenGL's row 0 is the bottom
    for (int col = 0; col < w; ++col) {
      const double d = depth_buffer_[static_cast<size_t>(gl_row) * w + col];
      const double z = znear / (1.0 - d * (1.0 - znear / zfar));
      metric_[static_cast<size_t>(row) * w + col] =
          (d >= 1.0 || z < config_.range_min || z > config_.range_max) ? 0.0f
                                                                       : static_cast<float>(z);
    }
  }
}

core::RgbdFrame RgbdCamera::capture(double time) {
  render(time);
  const int w = config_.width;
  const int h = config_.height;
  core::RgbdFrame frame;
  frame.time = time;
  frame.intrinsics = intrinsics_;
  frame.rgb.resize(egl_ ? rgb_flipped_.size() : 0);
  for (int row = 0; egl_ && row < h; ++row) {
    std::copy_n(&rgb_flipped_[static_cast<size_t>(h - 1 - row) * w * 3], w * 3,
                &frame.rgb[static_cast<size_t>(row) * w * 3]);
  }
  frame.depth.assign(static_cast<size_t>(w) * h, 0);
  const double cos_grazing =
      config_.grazing_angle_deg > 0.0 ? std::cos(config_.grazing_angle_deg * M_PI / 180.0) : -1.0;
  auto at = [&](int c, int r) { return metric_[static_cast<size_t>(r) * w + c]; };
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      const double z = at(col, row);
      if (z <= 0.0) continue;
      if (row > 0 && col > 0 && row + 1 < h && col + 1 < w) {
        const double zl = at(col - 1, row), zr = at(col + 1, row);
        const double zu = at(col, row - 1), zd = at(col, row + 1);
        if (config_.edge_threshold > 0.0) {
          const double jump =
              std::max({std::abs(zl - z), std::abs(zr - z), std::abs(zu - z), std::abs(zd - z)});
          if (jump > config_.edge_threshold + 0.01 * z) continue;  // depth edge: a hole
        }
        if (cos_grazing > -1.0 && zl > 0 && zr > 0 && zu > 0 && zd > 0) {
          // Surface normal from the back-projected neighbours; the view ray is the pixel ray.
          const auto point = [&](int c, int r, double depth) {
            return Eigen::Vector3d((c - intrinsics_.cx) / intrinsics_.fx * depth,
                                   (r - intrinsics_.cy) / intrinsics_.fy * depth, depth);
          };
          const Eigen::Vector3d dx = point(col + 1, row, zr) - point(col - 1, row, zl);
          const Eigen::Vector3d dy = point(col, row + 1, zd) - point(col, row - 1, zu);
          const Eigen::Vector3d normal = dx.cross(dy).normalized();
          const Eigen::Vector3d ray = point(col, row, z).normalized();
          if (std::abs(normal.dot(ray)) < cos_grazing) continue;  // grazing: a hole
        }
      }
      if (rng_.bernoulli(config_.dropout)) continue;
      const double sigma = config_.depth_sigma_a + config_.depth_sigma_b * z * z;
      const double noisy = sigma > 0.0 ? z + sigma * rng_.gaussian() : z;
      const double mm = std::round(noisy * 1000.0);
      frame.depth[static_cast<size_t>(row) * w + col] =
          static_cast<std::uint16_t>(std::clamp(mm, 0.0, 65535.0));
    }
  }
  return frame;
}

}  // namespace slamsim::sensors
