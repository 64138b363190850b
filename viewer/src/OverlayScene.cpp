#include "viewer/OverlayScene.h"

#include <algorithm>
#include <cmath>

namespace slamsim::viewer {

namespace {

// Heights of the overlays that have none of their own, above the floor so it does not hide
// them.
constexpr double kTrajectoryHeight = 0.02;   // m
constexpr double kParticleHeight = 0.05;     // m
constexpr double kLoopClosureHeight = 0.25;  // m
// Trajectories are drawn with segments at least this long, so hours of poses stay cheap.
constexpr double kMinSegment = 0.05;  // m
// At most this many points of a 3D scan are drawn (each is a geom).
constexpr size_t kMaxCloudPoints = 4000;

class GeomSink {
 public:
  explicit GeomSink(mjvScene& scene) : scene_(scene) {}

  mjvGeom* next() {
    if (scene_.ngeom >= scene_.maxgeom) return nullptr;
    return &scene_.geoms[scene_.ngeom++];
  }

  void line(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const float rgba[4],
            double width = 2.0) {
    mjvGeom* g = next();
    if (!g) return;
    mjv_initGeom(g, mjGEOM_LINE, nullptr, nullptr, nullptr, rgba);
    mjv_makeConnector(g, mjGEOM_LINE, width, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
    decorate(g);
  }

  void box(const Eigen::Vector3d& at, double half, const float rgba[4]) {
    mjvGeom* g = next();
    if (!g) return;
    const mjtNum size[3] = {half, half, half};
    const mjtNum pos[3] = {at.x(), at.y(), at.z()};
    mjv_initGeom(g, mjGEOM_BOX, size, pos, nullptr, rgba);
    decorate(g);
  }

  void sphere(const Eigen::Vector3d& at, double radius, const float rgba[4]) {
    mjvGeom* g = next();
    if (!g) return;
    const mjtNum size[3] = {radius, radius, radius};
    const mjtNum pos[3] = {at.x(), at.y(), at.z()};
    mjv_initGeom(g, mjGEOM_SPHERE, size, pos, nullptr, rgba);
    decorate(g);
  }

  void arrow(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double width,
             const float rgba[4]) {
    mjvGeom* g = next();
    if (!g) return;
    mjv_initGeom(g, mjGEOM_ARROW, nullptr, nullptr, nullptr, rgba);
    mjv_makeConnector(g, mjGEOM_ARROW, width, from.x(), from.y(), from.z(), to.x(), to.y(), to.z());
    decorate(g);
  }

 private:
  // Overlays glow in their own colour whatever the lighting, so a screenshot shows them as
  // they are.
  static void decorate(mjvGeom* g) {
    g->category = mjCAT_DECOR;
    g->emission = 1.0f;
    g->specular = 0.0f;
  }
  mjvScene& scene_;
};

Eigen::Vector3d planar(const core::Pose2& p, double z) { return {p.x, p.y, z}; }

void addLidar2d(const harness::LiveMeasurements& live, GeomSink& sink) {
  if (!live.scan) return;
  const core::LidarScan& scan = *live.scan;
  const Eigen::Vector3d origin = live.laser_in_world.translation();
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (!std::isfinite(r) || r < scan.range_min || r > scan.range_max) continue;
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const Eigen::Vector3d hit =
        live.laser_in_world * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.0);
    // Every fourth beam: all of them merge into a glow around the lidar.
    if (i % 4 == 0) sink.line(origin, hit, overlay_colour::kLidarBeam, 1.0);
    sink.box(hit, 0.02, overlay_colour::kLidarHit);
  }
}

// Points coloured by height over the lidar, blue low to red high.
void addLidar3d(const harness::LiveMeasurements& live, GeomSink& sink) {
  if (!live.cloud || live.cloud->points.empty()) return;
  const std::vector<core::PointCloud::Point>& points = live.cloud->points;
  const size_t stride =
      std::max<size_t>(1, (points.size() + kMaxCloudPoints - 1) / kMaxCloudPoints);
  const double base_z = live.lidar3d_in_world.translation().z();
  for (size_t i = 0; i < points.size(); i += stride) {
    const Eigen::Vector3d p =
        live.lidar3d_in_world * Eigen::Vector3d(points[i].x, points[i].y, points[i].z);
    const float h = static_cast<float>(std::clamp((p.z() - base_z + 1.5) / 4.0, 0.0, 1.0));
    const float rgba[4] = {h, 0.3f, 1.0f - h, 1.0f};
    sink.box(p, 0.012, rgba);
  }
}

template <typename PoseAt>
void addPolyline(size_t count, PoseAt pose_at, const float rgba[4], GeomSink& sink) {
  if (count < 2) return;
  Eigen::Vector3d last = pose_at(0);
  for (size_t i = 1; i < count; ++i) {
    const Eigen::Vector3d p = pose_at(i);
    if ((p - last).norm() < kMinSegment && i + 1 < count) continue;
    sink.line(last, p, rgba, 3.0);
    last = p;
  }
}

void addTruth(const std::vector<core::StampedPose3>& truth, GeomSink& sink) {
  addPolyline(
      truth.size(),
      [&](size_t i) {
        return Eigen::Vector3d(truth[i].position.x(), truth[i].position.y(),
                               truth[i].position.z() + kTrajectoryHeight);
      },
      overlay_colour::kTruth, sink);
}

void addEstimate(const std::vector<core::PoseEstimate>& poses, double z, GeomSink& sink) {
  addPolyline(
      poses.size(), [&](size_t i) { return planar(poses[i].pose, z); }, overlay_colour::kEstimate,
      sink);
}

void addParticles(const std::vector<core::Pose2>& particles, GeomSink& sink) {
  for (const core::Pose2& p : particles) {
    const Eigen::Vector3d from = planar(p, kParticleHeight);
    const Eigen::Vector3d to = from + 0.15 * Eigen::Vector3d(std::cos(p.yaw), std::sin(p.yaw), 0);
    sink.arrow(from, to, 0.01, overlay_colour::kParticle);
  }
}

void addLoopClosures(const PipelineSnapshot& pipeline, GeomSink& sink) {
  const std::vector<core::PoseEstimate>& poses = pipeline.trajectory;
  for (const core::LoopClosure& c : pipeline.loop_closures) {
    if (c.from_scan >= poses.size() || c.to_scan >= poses.size()) continue;
    sink.line(planar(poses[c.from_scan].pose, kLoopClosureHeight),
              planar(poses[c.to_scan].pose, kLoopClosureHeight), overlay_colour::kLoopClosure, 2.0);
  }
}

// The station's line of sight to the prism, while its sightings are current.
void addSightLine(const harness::LiveMeasurements& live, double now, GeomSink& sink) {
  if (!live.prism || now - live.prism->time > 1.0) return;
  sink.line(live.station_position, live.prism->position, overlay_colour::kSightLine, 2.0);
  sink.sphere(live.station_position, 0.08, overlay_colour::kSightLine);
}

}  // namespace

PipelineSnapshot snapshotPipeline(const core::SlamPipeline& pipeline, double time, bool with_map) {
  PipelineSnapshot s;
  s.time = time;
  s.trajectory = pipeline.trajectory();
  s.particles = pipeline.particlePoses();
  s.loop_closures = pipeline.loopClosures();
  if (with_map) s.map = pipeline.map();
  return s;
}

void addOverlays(const harness::LiveRun& run, const PipelineSnapshot& pipeline,
                 const OverlaySet& enabled, mjvScene& scene) {
  GeomSink sink(scene);
  const harness::LiveMeasurements& live = run.measurements();
  // Cheap and few first, so a full budget drops scan points rather than trajectories.
  if (enabled.truth) addTruth(run.groundTruth(), sink);
  const double estimate_z = run.groundTruth().empty()
                                ? kTrajectoryHeight
                                : run.groundTruth().front().position.z() + kTrajectoryHeight;
  if (enabled.estimate) {
    addEstimate(pipeline.trajectory.empty() ? run.onlineEstimates() : pipeline.trajectory,
                estimate_z + 0.03, sink);
  }
  if (enabled.loop_closures) addLoopClosures(pipeline, sink);
  if (enabled.total_station) addSightLine(live, run.time(), sink);
  if (enabled.particles) addParticles(pipeline.particles, sink);
  if (enabled.lidar2d) addLidar2d(live, sink);
  if (enabled.lidar3d) addLidar3d(live, sink);
}

std::vector<unsigned char> mapPanelPixels(const core::OccupancyRaster& map,
                                          const core::Pose2& truth,
                                          const std::optional<core::Pose2>& estimate, int size) {
  std::vector<unsigned char> rgb(static_cast<size_t>(size) * size * 3, 60);
  if (map.width() == 0 || map.height() == 0) return rgb;
  // The whole map fits the square panel, centred, cells square.
  const double cells_per_pixel = std::max(map.width(), map.height()) / static_cast<double>(size);
  const double off_x = (size * cells_per_pixel - map.width()) / 2.0;
  const double off_y = (size * cells_per_pixel - map.height()) / 2.0;
  for (int py = 0; py < size; ++py) {  // bottom row first: mjr_drawPixels' order
    const int row = static_cast<int>(std::floor((py + 0.5) * cells_per_pixel - off_y));
    for (int px = 0; px < size; ++px) {
      const int col = static_cast<int>(std::floor((px + 0.5) * cells_per_pixel - off_x));
      if (!map.contains(col, row)) continue;
      const core::OccupancyRaster::Cell c = map.at(col, row);
      const unsigned char v = c == core::OccupancyRaster::Cell::kOccupied ? 0
                              : c == core::OccupancyRaster::Cell::kFree   ? 235
                                                                          : 140;
      unsigned char* out = &rgb[(static_cast<size_t>(py) * size + px) * 3];
      out[0] = out[1] = out[2] = v;
    }
  }
  const auto dot = [&](const core::Pose2& p, const float colour[4]) {
    const double px =
        (p.x - map.originX()) / map.resolution() / cells_per_pixel + off_x / cells_per_pixel;
    const double py =
        (p.y - map.originY()) / map.resolution() / cells_per_pixel + off_y / cells_per_pixel;
    // A pose off the panel (or not a number, from a diverged filter) is not drawn.
    if (!(px >= 0.0 && py >= 0.0 && px < size && py < size)) return;
    for (int dy = -2; dy <= 2; ++dy) {
      for (int dx = -2; dx <= 2; ++dx) {
        const int x = static_cast<int>(px) + dx, y = static_cast<int>(py) + dy;
        if (x < 0 || y < 0 || x >= size || y >= size) continue;
        unsigned char* out = &rgb[(static_cast<size_t>(y) * size + x) * 3];
        for (int k = 0; k < 3; ++k) out[k] = static_cast<unsigned char>(colour[k] * 255.0f);
      }
    }
  };
  dot(truth, overlay_colour::kTruth);
  if (estimate) dot(*estimate, overlay_colour::kEstimate);
  return rgb;
}

}  // namespace slamsim::viewer
