#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "sensors_sim/noise/NoiseRng.h"
#include "sensors_sim/noise/ScalarNoise.h"
#include "sim/Scene.h"
#include "slam_core/messages/ImuSample.h"

namespace slamsim::config {
class ConfigNode;
}

namespace slamsim::sensors {

// Kalibr-style IMU parameters (continuous-time densities) plus turn-on bias, scale factor,
// quantization and saturation. Per sample at rate f: white sigma = density * sqrt(f); the bias
// random walk adds random_walk * sqrt(1/f) * N(0,1) each sample.
struct ImuAxisNoise {
  double noise_density = 0.0;  // accel m/s^2/sqrt(Hz), gyro rad/s/sqrt(Hz)
  double random_walk = 0.0;    // accel m/s^3/sqrt(Hz), gyro rad/s^2/sqrt(Hz)
  double turn_on_bias_sigma = 0.0;
  double scale_factor_sigma = 0.0;  // per-axis scale error ~ N(0, sigma^2), drawn once
  double quantization = 0.0;
  double saturation = 0.0;  // 0 = none
};

struct ImuConfig {
  double rate = 200.0;
  std::string mount = "imu";
  ImuAxisNoise accel;
  ImuAxisNoise gyro;

  static ImuConfig read(const config::ConfigNode& node, double max_rate);
};

// Each sample is the mean angular rate and mean specific force over the interval since the
// previous sample (what a real IMU's anti-aliasing filter and delta-angle/delta-velocity
// outputs deliver), then the noise model. Sampling the instantaneous state instead aliases the
// Mecanum rollers' vibration at the physics rate into the band: measured on the living room
// loop, integrating instantaneous gyro samples drifted 2.7 mrad per second from the true yaw.
class ImuSensor {
 public:
  ImuSensor(const ImuConfig& config, const sim::Scene& scene, std::uint64_t seed);

  // Samples must come in time order; the first one (no interval yet) is instantaneous.
  core::ImuSample sample(double time);
  // Noise-free specific force and angular rate at the current state.
  core::ImuSample truth(double time) const;

 private:
  // Noise-free mean over the interval since the previous sample, given the site's current
  // orientation (site to world) and world velocity.
  core::ImuSample intervalMean(double time, const Eigen::Matrix3d& orientation,
                               const Eigen::Vector3d& velocity) const;

  ImuConfig config_;
  const sim::Scene& scene_;
  int site_;
  NoiseRng rng_;
  // Site state at the previous sample: world-frame orientation and linear velocity.
  bool has_previous_ = false;
  double previous_time_ = 0.0;
  Eigen::Matrix3d previous_orientation_;
  Eigen::Vector3d previous_velocity_;
  std::array<std::unique_ptr<ScalarNoise>, 3> accel_noise_;
  std::array<std::unique_ptr<ScalarNoise>, 3> gyro_noise_;
};

}  // namespace slamsim::sensors
