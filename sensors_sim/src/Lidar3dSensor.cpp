#include "sensors_sim/Lidar3dSensor.h"

#include <cmath>

#include "config/ConfigNode.h"
#include "sensors_sim/SiteFrame.h"

namespace slamsim::sensors {
namespace {

constexpr double kDeg = M_PI / 180.0;
// Prism rotation rates of the rosette (rad/s); their ratio is irrational, so the pattern
// never repeats.
constexpr double kPrismRate1 = 2.0 * M_PI * 97.0;
constexpr double kPrismRate2 = -2.0 * M_PI * 97.0 * 0.6180339887498949;

}  // namespace

Lidar3dConfig Lidar3dConfig::read(const config::ConfigNode& node, double max_rate) {
  using config::Range;
  Lidar3dConfig c;
  c.pattern = node.getString("pattern", "spinning", {"spinning", "rosette"}) == "rosette"
                  ? Pattern::kRosette
                  : Pattern::kSpinning;
  c.rate = node.getDouble("rate", c.rate, {0.0, max_rate, true, false});
  c.mount = node.getString("mount", c.mount);
  c.range_min = node.getDouble("range_min", c.range_min, Range::nonNegative());
  c.range_max = node.getDouble("range_max", c.range_max, Range::positive());
  if (c.range_max <= c.range_min) node.fail("range_max", "must be greater than range_min");
  c.rings = static_cast<int>(node.getInt("rings", c.rings, {1, 256}));
  c.vertical_min_deg = node.getDouble("vertical_min_deg", c.vertical_min_deg, {-90.0, 90.0});
  c.vertical_max_deg = node.getDouble("vertical_max_deg", c.vertical_max_deg, {-90.0, 90.0});
  if (c.vertical_max_deg < c.vertical_min_deg) {
    node.fail("vertical_max_deg", "must not be below vertical_min_deg");
  }
  c.azimuth_steps = static_cast<int>(node.getInt("azimuth_steps", c.azimuth_steps, {1, 100000}));
  c.fov_horizontal_deg =
      node.getDouble("fov_horizontal_deg", c.fov_horizontal_deg, {0.0, 180.0, true});
  c.fov_vertical_deg = node.getDouble("fov_vertical_deg", c.fov_vertical_deg, {0.0, 180.0, true});
  c.points_per_scan =
      static_cast<int>(node.getInt("points_per_scan", c.points_per_scan, {1, 2000000}));
  node.getBool("enabled", true);
  const config::ConfigNode noise = node.child("noise");
  c.range_sigma = noise.getDouble("range_sigma", c.range_sigma, Range::nonNegative());
  c.range_sigma_per_m =
      noise.getDouble("range_sigma_per_m", c.range_sigma_per_m, Range::nonNegative());
  c.dropout = noise.getDouble("dropout", c.dropout, Range::closed(0.0, 1.0));
  noise.done();
  node.done();
  return c;
}

Lidar3dSensor::Lidar3dSensor(const Lidar3dConfig& config, const sim::Scene& scene,
                             std::uint64_t seed)
    : config_(config),
      scene_(scene),
      site_(scene.mountSite(config.mount)),
      rays_(scene.model(), scene.data()),
      rng_(seed, "lidar3d") {}

double Lidar3dSensor::pointTime(std::int64_t n) const {
  if (config_.pattern == Lidar3dConfig::Pattern::kSpinning) {
    // All rings of one firing share its time.
    const std::int64_t firing = n / config_.rings;
    return static_cast<double>(firing) / (config_.azimuth_steps * config_.rate);
  }
  return static_cast<double>(n) / (config_.points_per_scan * config_.rate);
}

Eigen::Vector3d Lidar3dSensor::direction(std::int64_t n, std::uint16_t* ring) const {
  double azimuth = 0.0;
  double elevation = 0.0;
  if (config_.pattern == Lidar3dConfig::Pattern::kSpinning) {
    const int r = static_cast<int>(n % config_.rings);
    const std::int64_t firing = (n / config_.rings) % config_.azimuth_steps;
    azimuth = 2.0 * M_PI * static_cast<double>(firing) / config_.azimuth_steps;
    const double span = config_.vertical_max_deg - config_.vertical_min_deg;
    elevation =
        (config_.vertical_min_deg + (config_.rings > 1 ? span * r / (config_.rings - 1) : 0.0)) *
        kDeg;
    *ring = static_cast<std::uint16_t>(r);
  } else {
    const double t = pointTime(n);
    const double u = 0.5 * (std::cos(kPrismRate1 * t) + std::cos(kPrismRate2 * t));
    const double v = 0.5 * (std::sin(kPrismRate1 * t) + std::sin(kPrismRate2 * t));
    azimuth = u * 0.5 * config_.fov_horizontal_deg * kDeg;
    elevation = v * 0.5 * config_.fov_vertical_deg * kDeg;
    *ring = 0;
  }
  return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
          std::sin(elevation)};
}

std::optional<core::PointCloud> Lidar3dSensor::update(double time) {
  const std::int64_t per_scan = config_.pointsPerScan();
  const std::int64_t scan = next_point_ / per_scan;
  const std::int64_t scan_end = (scan + 1) * per_scan;
  if (next_point_ % per_scan == 0) {
    cloud_ = core::PointCloud();
    cloud_.time = static_cast<double>(scan) / config_.rate;
  }
  // Every point due by `time` (and within this scan) is cast now, at this step's state.
  std::int64_t last = next_point_;
  while (last < scan_end && pointTime(last) <= time + 1e-9) ++last;
  if (last > next_point_) {
    const SiteFrame frame = SiteFrame::of(scene_.data(), site_);
    const size_t count = static_cast<size_t>(last - next_point_);
    batch_dirs_.resize(count);
    batch_rings_.resize(count);
    batch_local_.resize(count);
    for (size_t i = 0; i < count; ++i) {
      batch_local_[i] = direction(next_point_ + static_cast<std::int64_t>(i), &batch_rings_[i]);
      batch_dirs_[i] = frame.rotation * batch_local_[i];
    }
    rays_.castAll(frame.position, batch_dirs_, batch_ranges_);
    for (size_t i = 0; i < count; ++i) {
      const double r = batch_ranges_[i];
      if (r < config_.range_min || r > config_.range_max) continue;  // no return
      if (rng_.bernoulli(config_.dropout)) continue;
      const double sigma = config_.range_sigma + config_.range_sigma_per_m * r;
      const double measured = sigma > 0.0 ? r + sigma * rng_.gaussian() : r;
      const Eigen::Vector3d p = measured * batch_local_[i];
      core::PointCloud::Point point;
      point.x = static_cast<float>(p.x());
      point.y = static_cast<float>(p.y());
      point.z = static_cast<float>(p.z());
      point.time =
          static_cast<float>(pointTime(next_point_ + static_cast<std::int64_t>(i)) - cloud_.time);
      point.ring = batch_rings_[i];
      cloud_.points.push_back(point);
    }
    next_point_ = last;
  }
  if (next_point_ < scan_end) return std::nullopt;
  return std::move(cloud_);
}

}  // namespace slamsim::sensors
