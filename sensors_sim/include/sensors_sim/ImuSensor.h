#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "config/ConfigNode.h"
#include "sensors_sim/noise/ScalarNoise.h"
#include "sim/Scene.h"
#include "slam_core/messages/ImuSample.h"
#include "slam_core/random/SeededRng.h"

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

  // The keys of one axis in `sensors.imu.noise`, each prefixed by the axis ("gyro_random_walk").
  template <class Fields>
  void fields(Fields& f, const std::string& axis) {
    using config::Range;
    const auto key = [&axis](const char* name) { return axis + "_" + name; };
    f(key("noise_density").c_str(), noise_density, Range::nonNegative());
    f(key("random_walk").c_str(), random_walk, Range::nonNegative());
    f(key("turn_on_bias_sigma").c_str(), turn_on_bias_sigma, Range::nonNegative());
    f(key("scale_factor_sigma").c_str(), scale_factor_sigma, Range::closed(0.0, 0.1));
    f(key("quantization").c_str(), quantization, Range::nonNegative());
    f(key("saturation").c_str(), saturation, Range::nonNegative());
  }
};

struct ImuConfig {
  double rate = 200.0;
  std::string mount = "imu";
  ImuAxisNoise accel;
  ImuAxisNoise gyro;

  // The keys of `sensors.imu` (config/ConfigFields.h).
  template <class Fields>
  void fields(Fields& f) {
    f("rate", rate);  // in (0, physics rate], checked by validate()
    f("mount", mount);
    f.group("noise", [&](auto& noise) {
      accel.fields(noise, "accel");
      gyro.fields(noise, "gyro");
    });
  }
  // Checks the rate against the physics rate `max_rate`, after fields().
  void validate(const config::ConfigNode& node, double max_rate) const;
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
  core::SeededRng rng_;
  // Site state at the previous sample: world-frame orientation and linear velocity.
  bool has_previous_ = false;
  double previous_time_ = 0.0;
  Eigen::Matrix3d previous_orientation_;
  Eigen::Vector3d previous_velocity_;
  std::array<std::unique_ptr<ScalarNoise>, 3> accel_noise_;
  std::array<std::unique_ptr<ScalarNoise>, 3> gyro_noise_;
};

}  // namespace slamsim::sensors
