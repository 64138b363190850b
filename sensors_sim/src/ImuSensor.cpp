#include "sensors_sim/ImuSensor.h"

#include <Eigen/Geometry>
#include <cmath>

#include "config/ConfigNode.h"

namespace slamsim::sensors {
namespace {

std::unique_ptr<ScalarNoise> makeAxis(const ImuAxisNoise& a, double rate, core::SeededRng& rng) {
  ScalarNoiseSpec spec;
  spec.stddev = a.noise_density * std::sqrt(rate);
  spec.random_walk = a.random_walk;
  spec.bias_stddev = a.turn_on_bias_sigma;
  spec.scale_factor = a.scale_factor_sigma * rng.gaussian();
  spec.precision = a.quantization;
  if (a.saturation > 0.0) {
    spec.min = -a.saturation;
    spec.max = a.saturation;
  }
  return std::make_unique<ScalarNoise>(spec, rng);
}

}  // namespace

void ImuConfig::validate(const config::ConfigNode& node, double max_rate) const {
  // The physics rate bounds the rate, which fields() cannot know: a rate given in the file is
  // checked here, with the message of any other range.
  node.getDouble("rate", rate, {0.0, max_rate, true, false});
}

ImuSensor::ImuSensor(const ImuConfig& config, const sim::Scene& scene, std::uint64_t seed)
    : config_(config), scene_(scene), site_(scene.mountSite(config.mount)), rng_(seed, "imu") {
  for (int i = 0; i < 3; ++i) accel_noise_[i] = makeAxis(config.accel, config.rate, rng_);
  for (int i = 0; i < 3; ++i) gyro_noise_[i] = makeAxis(config.gyro, config.rate, rng_);
}

core::ImuSample ImuSensor::truth(double time) const {
  const mjModel* m = scene_.model();
  mjData* d = scene_.data();
  // mj_step leaves body accelerations (cacc) stale unless the model has acceleration sensors;
  // this fills them from the current qacc. The world's acceleration is -gravity, so a resting
  // IMU reads +g up, as a real accelerometer does.
  mj_rnePostConstraint(m, d);
  mjtNum acc[6];
  mjtNum vel[6];
  mj_objectAcceleration(m, d, mjOBJ_SITE, site_, acc, 1);
  mj_objectVelocity(m, d, mjOBJ_SITE, site_, vel, 1);
  core::ImuSample s;
  s.time = time;
  s.accel = Eigen::Vector3d(acc[3], acc[4], acc[5]);
  s.gyro = Eigen::Vector3d(vel[0], vel[1], vel[2]);
  return s;
}

namespace {

struct SiteState {
  Eigen::Matrix3d orientation;  // site to world
  Eigen::Vector3d velocity;     // world frame
};

SiteState siteState(const mjModel* m, mjData* d, int site) {
  SiteState state;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) state.orientation(r, c) = d->site_xmat[9 * site + 3 * r + c];
  }
  mjtNum vel[6];
  mj_objectVelocity(m, d, mjOBJ_SITE, site, vel, 0);
  state.velocity = Eigen::Vector3d(vel[3], vel[4], vel[5]);
  return state;
}

}  // namespace

core::ImuSample ImuSensor::intervalMean(double time, const Eigen::Matrix3d& orientation,
                                        const Eigen::Vector3d& velocity) const {
  const double dt = time - previous_time_;
  if (!has_previous_ || dt <= 0.0) return truth(time);
  // Mean body rate: the rotation between the two orientations, in the earlier body frame,
  // over the interval (exact for a constant axis).
  const Eigen::AngleAxisd turn(previous_orientation_.transpose() * orientation);
  const Eigen::Vector3d rotation = turn.angle() * turn.axis();
  // Mean specific force: the world velocity change minus gravity, seen from the body at
  // mid-interval.
  const Eigen::Matrix3d mid =
      previous_orientation_ * Eigen::AngleAxisd(0.5 * turn.angle(), turn.axis()).toRotationMatrix();
  const mjtNum* g = scene_.model()->opt.gravity;
  const Eigen::Vector3d world_force =
      (velocity - previous_velocity_) / dt - Eigen::Vector3d(g[0], g[1], g[2]);
  core::ImuSample s;
  s.time = time;
  s.gyro = rotation / dt;
  s.accel = mid.transpose() * world_force;
  return s;
}

core::ImuSample ImuSensor::sample(double time) {
  const SiteState now = siteState(scene_.model(), scene_.data(), site_);
  core::ImuSample s = intervalMean(time, now.orientation, now.velocity);
  has_previous_ = true;
  previous_time_ = time;
  previous_orientation_ = now.orientation;
  previous_velocity_ = now.velocity;
  const double dt = 1.0 / config_.rate;
  for (int i = 0; i < 3; ++i) s.accel[i] = accel_noise_[i]->apply(s.accel[i], dt);
  for (int i = 0; i < 3; ++i) s.gyro[i] = gyro_noise_[i]->apply(s.gyro[i], dt);
  return s;
}

}  // namespace slamsim::sensors
