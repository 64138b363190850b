#include "sensors_sim/Lidar2dSensor.h"

#include <cmath>
#include <utility>

#include "config/ConfigNode.h"
#include "sensors_sim/SiteFrame.h"

namespace slamsim::sensors {

void Lidar2dConfig::validate(const config::ConfigNode& node, double max_rate) const {
  // The physics rate bounds the rate, which fields() cannot know: a rate given in the file is
  // checked here, with the message of any other range.
  node.getDouble("rate", rate, {0.0, max_rate, true, false});
  if (range_max <= range_min) node.fail("range_max", "must be greater than range_min");
}

Lidar2dSensor::Lidar2dSensor(const Lidar2dConfig& config, const sim::Scene& scene,
                             std::uint64_t seed)
    : Lidar2dSensor(config, scene, seed, RayCaster(scene.model(), scene.data())) {}

Lidar2dSensor::Lidar2dSensor(const Lidar2dConfig& config, const sim::Scene& scene,
                             std::uint64_t seed, RayCaster rays)
    : config_(config),
      scene_(scene),
      site_(scene.mountSite(config.mount)),
      rays_(std::move(rays)),
      rng_(seed, "lidar2d"),
      increment_(config.fov / config.beams) {
  noise_.range_min = config.range_min;
  noise_.range_max = config.range_max;
  noise_.sigma = config.range_sigma;
  noise_.sigma_per_m = config.range_sigma_per_m;
  noise_.bias = config.bias_mean + config.bias_stddev * rng_.gaussian();
  noise_.precision = config.precision;
  noise_.dropout = config.dropout;
  noise_.outlier = config.outlier;
  noise_.clamp = true;  // a scan reports ranges within its limits
  startScan(0);
}

double Lidar2dSensor::updateRate(double physics_rate) const {
  return config_.motion_distortion ? physics_rate : config_.rate;
}

void Lidar2dSensor::startScan(std::int64_t index) {
  scan_index_ = index;
  next_beam_ = 0;
  scan_ = core::LidarScan();
  scan_.time = static_cast<double>(index) / config_.rate;
  scan_.angle_min = config_.angle_min;
  scan_.angle_increment = increment_;
  scan_.range_min = config_.range_min;
  scan_.range_max = config_.range_max;
  scan_.ranges.assign(config_.beams, core::LidarScan::kNoReturn);
  scan_.beam_time.resize(config_.beams);
  for (int i = 0; i < config_.beams; ++i) {
    scan_.beam_time[i] = config_.motion_distortion ? i / (config_.beams * config_.rate) : 0.0;
  }
}

double Lidar2dSensor::trueRange(int beam) const {
  const SiteFrame frame = SiteFrame::of(scene_.data(), site_);
  const double a = beamAngle(beam);
  const Eigen::Vector3d direction = frame.rotation * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
  return rays_.cast(frame.position, direction);
}

std::vector<double> Lidar2dSensor::instantaneousRanges() const {
  std::vector<double> ranges(config_.beams);
  for (int i = 0; i < config_.beams; ++i) {
    const double r = trueRange(i);
    ranges[i] = (r < config_.range_min || r > config_.range_max) ? core::LidarScan::kNoReturn : r;
  }
  return ranges;
}

std::optional<core::LidarScan> Lidar2dSensor::update(double time) {
  const double eps = 1e-9;
  while (next_beam_ < config_.beams && scan_.time + scan_.beam_time[next_beam_] <= time + eps) {
    scan_.ranges[next_beam_] = applyRangeNoise(noise_, trueRange(next_beam_), rng_);
    ++next_beam_;
  }
  if (next_beam_ < config_.beams) return std::nullopt;
  core::LidarScan done = std::move(scan_);
  startScan(scan_index_ + 1);
  return done;
}

}  // namespace slamsim::sensors
