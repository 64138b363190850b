#include "sensors_sim/Lidar3dSensor.h"

#include <cmath>
#include <utility>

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

void Lidar3dConfig::validate(const config::ConfigNode& node, double max_rate) const {
  // The physics rate bounds the rate, which fields() cannot know: a rate given in the file is
  // checked here, with the message of any other range.
  node.getDouble("rate", rate, {0.0, max_rate, true, false});
  if (range_max <= range_min) node.fail("range_max", "must be greater than range_min");
  if (vertical_max_deg < vertical_min_deg) {
    node.fail("vertical_max_deg", "must not be below vertical_min_deg");
  }
}

Lidar3dSensor::Lidar3dSensor(const Lidar3dConfig& config, const sim::Scene& scene,
                             std::uint64_t seed)
    : Lidar3dSensor(config, scene, seed, RayCaster(scene.model(), scene.data())) {}

Lidar3dSensor::Lidar3dSensor(const Lidar3dConfig& config, const sim::Scene& scene,
                             std::uint64_t seed, RayCaster rays)
    : config_(config),
      scene_(scene),
      site_(scene.mountSite(config.mount)),
      rays_(std::move(rays)),
      rng_(seed, "lidar3d") {
  noise_.range_min = config.range_min;
  noise_.range_max = config.range_max;
  noise_.sigma = config.range_sigma;
  noise_.sigma_per_m = config.range_sigma_per_m;
  noise_.dropout = config.dropout;
}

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
    cloud_.duration = pointTime(scan_end - 1) - cloud_.time;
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
      const double measured = applyRangeNoise(noise_, batch_ranges_[i], rng_);
      if (!std::isfinite(measured)) continue;  // no return, or dropped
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
